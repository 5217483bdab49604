"""The artefacts a `profile` result may make, by name: what each is, as the help of its
`camtool profile` option (`--NAME`, with - for _). A kind's result says which it makes
(kinds.results.ProfileResult.MAKES); the command's options are these, one each. A module of no
package, so that the command can build its options without importing the library."""

from __future__ import annotations

#: Name -> the help of its option. dxf_points is the --dxf-points flag (the --dxf drawing's
#: point form); every other one is an option that takes the file to write.
ARTEFACTS = {
    "dxf": "Write a DXF drawing (mm, R2010): the plates (the assembly, and a sheet per plate with its layout; "
           "contours as fitted arcs), a barrel cam's developed groove, or a roller-gear cam in the turret's plane "
           "with its ribs developed; each on a sheet with a data block.",
    "dxf_points": "With --dxf: a parallel cam's contours as point polylines instead of fitted arcs.",
    "pdf": "Write the plates' sheets as a PDF, one page per plate (needs matplotlib).",
    "csv": "Write the contour points (mm), or a barrel cam's machining coordinates (Eq 3-13, 3-14).",
    "plot": "Draw the cam and its pressure angles to a figure (.png, .jpg, .svg or .pdf).",
    "stl": "Write a barrel or roller-gear cam's solid (the blank less the grooves) as binary STL, mm.",
    "flanks_stl": "Write a barrel or roller-gear cam's flanks (every groove, index and dwell, out of the material) "
                  "as binary STL, mm.",
    "step": "Write a barrel or roller-gear cam's solid as one B-rep in a STEP file (AP214, mm; needs camtool[cad]).",
}
#: The artefacts that are a form of another's file, not a file of their own (--dxf-points of --dxf).
FORMS = {"dxf_points": "dxf"}


def option(artefact: str) -> str:
    """The `camtool profile` option of an artefact."""
    return "--" + artefact.replace("_", "-")
