"""camtool as a library: one function per job, over a spec given as a YAML file's path, a
mapping or a validated `camtool.spec.Spec`.

    from camtool import api
    r = api.size("specs/book-5.12-ex1.yaml")
    r.passed, r.failures, r.sizing.torques.design, r.to_dict()   # to_dict() is `--json`

    g = api.gcode("specs/book-11.2-example1.yaml")
    g.program          # the NC text; nothing is written to a file

Bad input raises `camtool.errors.BadInput` (the CLI's exit 2); a result whose `failures` are
not empty fails a required check (exit 3). See docs/api.md.
"""

from .analyze import analyze
from .batch import BatchResult, JobRecord, batch
from .gcode import gcode
from .jobs import life, profile, size
from ..kinds.barrel import BarrelGcodeResult, BarrelProfileResult
from ..kinds.parallel import ParallelProfileResult
from ..kinds.plate import PlateGcodeResult
from ..kinds.roller_gear import RollerGearGcodeResult, RollerGearProfileResult
from ..kinds.solid import SolidCamResult
from .results import AnalyzeResult, GcodeResult, JobResult, LifeResult, ProfileResult, ServoResult, SizeResult
from .servo import servo
from .source import Source, SpecLike, open_spec, spec_schema
from .sweep import Axis, Condition, Point, SweepResult, sweep

__all__ = ["AnalyzeResult", "Axis", "BarrelGcodeResult", "BarrelProfileResult", "BatchResult", "Condition",
           "GcodeResult", "JobRecord", "JobResult", "LifeResult", "ParallelProfileResult", "PlateGcodeResult", "Point",
           "ProfileResult", "RollerGearGcodeResult", "RollerGearProfileResult", "ServoResult", "SizeResult",
           "SolidCamResult", "Source", "SpecLike", "SweepResult", "analyze", "batch", "gcode", "life", "open_spec",
           "profile", "servo", "size", "spec_schema", "sweep"]
