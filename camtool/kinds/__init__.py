"""The kinds of cam and of NC job, each a module that registers itself (`registry.register`):
the parallel indexer's plate cams, the barrel and roller-gear cams, and the plate cam's NC job;
then the kinds of other packages, through the entry-point group `camtool.kinds`. Importing this
package makes them all known (camtool.api does); docs/extending.md says how to add one."""

from . import registry
from . import parallel, barrel, roller_gear, plate  # noqa: F401  (each registers itself)

registry.load_plugins()

__all__ = ["registry"]
