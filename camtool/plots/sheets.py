"""The plates' sheets as a PDF for people: the region of modelspace each paperspace layout of a
DXF drawing shows in its viewport (drawing.dxf.plates_dxf makes one per plate), rendered by
ezdxf's drawing add-on with matplotlib on a page of the layout's paper size, black on white."""

from __future__ import annotations

import io

from . import pyplot


def sheets_pdf(dxf: bytes) -> bytes:
    """A PDF of every paperspace layout of the DXF drawing `dxf`, one page each."""
    import ezdxf
    from ezdxf.addons.drawing import Frontend, RenderContext
    from ezdxf.addons.drawing.config import BackgroundPolicy, ColorPolicy, Configuration
    from ezdxf.addons.drawing.matplotlib import MatplotlibBackend

    plt = pyplot()
    from matplotlib.backends.backend_pdf import PdfPages

    doc = ezdxf.read(io.StringIO(dxf.decode("utf-8")))
    config = Configuration(background_policy=BackgroundPolicy.WHITE, color_policy=ColorPolicy.BLACK)
    msp = doc.modelspace()
    out = io.BytesIO()
    with PdfPages(out) as pdf:
        for name in doc.layout_names_in_taborder():
            if name == "Model":
                continue
            # the sheet is the region of modelspace the layout's viewport shows (status 1 is the
            # paper itself)
            views = [v for v in doc.layouts.get(name).query("VIEWPORT") if v.dxf.status >= 2]
            if not views:
                continue
            v = views[0]
            half_h = 0.5 * v.dxf.view_height
            half_w = half_h * v.dxf.width / v.dxf.height
            cx, cy = v.dxf.view_center_point.x, v.dxf.view_center_point.y
            page = doc.layouts.get(name).dxf_layout.dxf
            W, H, m = page.paper_width, page.paper_height, page.left_margin
            fig = plt.figure(figsize=(W / 25.4, H / 25.4))
            ax = fig.add_axes((m / W, m / H, 1.0 - 2 * m / W, 1.0 - 2 * m / H))
            ctx = RenderContext(doc)
            Frontend(ctx, MatplotlibBackend(ax), config=config).draw_layout(msp, finalize=False)
            ax.set_xlim(cx - half_w, cx + half_w)
            ax.set_ylim(cy - half_h, cy + half_h)
            ax.set_aspect("equal", adjustable="box")
            ax.set_axis_off()
            fig.text(0.5, 0.985, name, ha="center", va="top", fontsize=9)
            pdf.savefig(fig)
            plt.close(fig)
    return out.getvalue()
