"""`camtool gcode` for a cylindrical cam (machining.cylinder, book 11.1): the groove program,
its node table, and its checks."""

from __future__ import annotations


from .options import count_blocks, emit_program, rs274_line


def _table_csv(rows) -> str:
    """Table 11-1 as CSV; lift, dy, y_lin and y_corr as magnitudes, as the book prints them."""
    import csv
    import io

    from ..nc.cylinder import COLUMNS

    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(COLUMNS)
    for r in rows:
        out = []
        for c in COLUMNS:
            v = r[c]
            if v is None:
                out.append("")
            elif c in ("lift_mm", "dy_mm", "y_lin_mm", "y_corr_mm"):
                out.append(f"{abs(v):.4f}")
            elif isinstance(v, float):
                out.append(f"{v:.4f}")
            else:
                out.append(str(v))
        w.writerow(out)
    return buf.getvalue()


def run_cylinder(spec, spec_obj, m, name, outputs, integer_units, as_json):
    from ..dialects.base import get_dialect
    from ..errors import BadInput
    from ..nc.barrel import build_barrel_job
    from ..nc.verify_job import verify_barrel
    from .options import about

    cyl = m.cylinder
    with about(spec):
        job = build_barrel_job(spec_obj.name, m, cyl.motion.build())
        if name == "bk211":
            writer = get_dialect("bk211", unit=cyl.linear_unit_mm, rotary_unit=1.0 / cyl.rotary_pulses_per_deg)
            units = (cyl.linear_unit_mm, 1.0 / cyl.rotary_pulses_per_deg, cyl.linear_unit_mm)
        else:
            writer = get_dialect("fanuc", integer_unit=integer_units, incremental=True, rotary="A")
            units = (writer.unit,) * 3
        try:
            text = writer.render(job.program)
        except ValueError as exc:
            raise BadInput(f"machining.dialect: {exc}") from None
    report = verify_barrel(text, job, name, units, m.cutter_diameter_mm, integer_words=bool(integer_units))
    failures = [f"axis {a} does not return to zero ({n:+d} counts)" for a, n in report["closure"].items() if n]
    if not report["nodes_reached"]:
        failures.append("the program's cut does not pass through the node table")
    bound = report["deviation_bound_mm"]
    if report["max_deviation_mm"] > bound:
        failures.append(f"the cut deviates {report['max_deviation_mm']:.4f} mm from the groove path, more than the "
                        f"chord tolerance and the rounding allow ({bound:.4f} mm); use a smaller step_deg or node_step: chord")
    rs = report["rs274"]
    if rs.get("accepted") is False:
        failures.append(f"rs274 rejects the program: {rs['message']}")
    elif rs.get("accepted") and not (rs["nodes_reached"] and rs["returns_home"]):
        failures.append("rs274 reads the program differently: " + ("its cut misses nodes of the table"
                        if not rs["nodes_reached"] else "the tool does not return to the origin"))
    blocks = count_blocks(text)
    output = outputs.targets["-o"].given if "-o" in outputs else None
    table_csv = outputs.targets["--table"].given if "--table" in outputs else None
    result = {
        "dialect": name,
        "blocks": blocks,
        "nodes": len(job.table.rows),
        "x_pulses_total": report["x_pulses_total"],
        "table_pulses_total": report["table_pulses_total"],
        "closure": report["closure"],
        "max_deviation_mm": report["max_deviation_mm"],
        "deviation_bound_mm": bound,
        "width_gain_min_mm": job.gain_min_mm,
        "width_gain_max_mm": job.gain_max_mm,
        "groove_width_min_mm": job.width_min_mm,
        "groove_width_max_mm": job.width_max_mm,
        "passes": job.passes,
        "rs274": rs,
        "output": output,
        "table": table_csv,
        "failures": failures,
    }
    def summary(out, headline):
        out.print(f"{headline}: {blocks} blocks over {len(job.table.rows)} nodes; cam curve "
                  f"{report['x_pulses_total']:+d} X and {report['table_pulses_total']:+d} table pulses; "
                  f"closure X {report['closure']['X']:+d}, table {report['closure']['Y']:+d}, Z {report['closure']['Z']:+d}; "
                  f"deviation {report['max_deviation_mm']:.4f} mm (bound {bound:.4f})")
        out.print(rs274_line(rs))
        if m.cutter_radius_offset_mm > 0:
            out.print(f"micro compensation {m.cutter_radius_offset_mm:g} mm: groove {job.width_min_mm:.3f} ... "
                      f"{job.width_max_mm:.3f} mm; offsets " + ", ".join(f"{p['flank']} {p['offset_mm']:.3f}" for p in job.passes))

    contents = {"--table": _table_csv(job.table.rows)} if table_csv else {}
    emit_program(text, result, outputs, contents, as_json, failures, summary)
