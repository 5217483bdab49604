"""Output files: checked before any work, rendered in memory, written together at the end.

The contract (README, "Output files"):

- `-` and `/dev/stdout` mean standard output. Any other path must be a regular file, a path
  that does not exist yet in an existing folder, or a symbolic link to one of those, which is
  written through to its target. A device, FIFO, socket or folder is refused (exit 2), so
  `-o /dev/null --force` never replaces /dev/null.
- Two options that name one file are refused, and so is a folder the user cannot write to.
- An existing file is kept unless `--force`; without it the file is created with a hard link
  that fails if anything appeared at the path meanwhile, so concurrent runs cannot overwrite each
  other.
- Every output is first written to a temporary file beside its target, named
  `.camtool-<pid>.<random>.<name>`; only when all of them are complete are they moved onto their
  targets. If a move fails, the targets this run created are removed and the files it replaced
  are put back. A temporary file is removed on any error, on Ctrl-C and on SIGTERM; one that a
  killed run (SIGKILL) left behind is removed by the next camtool run that writes to the same
  folder, once no process of that pid is alive.
"""

from __future__ import annotations

import errno
import os
import secrets
import stat
import sys
from dataclasses import dataclass
from pathlib import Path

from .errors import BadInput

STDOUT_NAMES = ("-", "/dev/stdout")
TEMP_PREFIX = ".camtool-"


@dataclass(frozen=True)
class Target:
    """Where one option's output goes: `path` (a regular file, symlinks resolved) or standard
    output (`path` None)."""

    option: str
    given: str
    path: Path | None

    @property
    def label(self) -> str:
        return f"{self.option} {self.given}"

    @property
    def file(self) -> Path:
        """The regular file this target writes (not standard output)."""
        if self.path is None:
            raise ValueError(f"{self.label} is standard output, not a file")
        return self.path


def resolve_target(option: str, given: str, force: bool) -> Target:
    """Check one output path before any work is done (exit 2 with the fix if it cannot be written)."""
    if given in STDOUT_NAMES:
        return Target(option, given, None)
    p = Path(given)
    label = f"{option} {given}"
    try:
        if p.is_symlink():
            try:
                p = p.resolve(strict=False)
            except (RuntimeError, OSError):
                raise BadInput(f"{label}: the symbolic link cannot be followed (a loop?); give a file name") from None
        st = os.stat(p) if os.path.lexists(p) else None
    except OSError as exc:
        raise BadInput(f"{label}: cannot use this path ({exc.strerror})") from None
    if st is None and Path(given).is_symlink() and not force:
        raise BadInput(f"{label}: a symbolic link to nothing is there; pass --force to write through it")
    if st is not None:
        if stat.S_ISDIR(st.st_mode):
            raise BadInput(f"{label}: is a folder; give a file name")
        if not stat.S_ISREG(st.st_mode):
            raise BadInput(f"{label}: is not a regular file (a device, FIFO or socket); camtool writes only files, "
                           "or '-' for standard output")
        if not force:
            raise BadInput(f"{label}: file exists; pass --force to overwrite it")
    folder = p.parent if str(p.parent) else Path(".")
    if not folder.is_dir():
        raise BadInput(f"{label}: folder {folder} does not exist; create it first")
    if not os.access(folder, os.W_OK | os.X_OK):
        raise BadInput(f"{label}: folder {folder} is not writable; choose another folder")
    return Target(option, given, Path(os.path.abspath(p)))


class Outputs:
    """The output files of one command. Create it before any work: it checks every path (and
    that no two options name one file); `write` then puts all contents in place together."""

    def __init__(self, force: bool, **options: str | None):
        self.force = force
        self.targets: dict[str, Target] = {}
        seen: dict[Path | None, str] = {}
        for option, given in options.items():
            if not given:
                continue
            t = resolve_target(option, given, force)
            key = t.path
            if key in seen:
                where = "standard output" if key is None else str(key)
                raise BadInput(f"{t.label}: {seen[key]} already writes to {where}; give each output its own file")
            seen[key] = t.label
            self.targets[option] = t

    def __contains__(self, option: str) -> bool:
        return option in self.targets

    @property
    def uses_stdout(self) -> bool:
        return any(t.path is None for t in self.targets.values())

    def write(self, contents: dict[str, bytes | str]) -> list[str]:
        """Write `contents` (option -> data) to the targets; returns what was written, for the
        report. All or nothing for the files; standard output comes last."""
        data = {o: (c.encode("utf-8") if isinstance(c, str) else c) for o, c in contents.items()}
        files = [(self.targets[o], d) for o, d in data.items() if self.targets[o].path is not None]
        commit(files, self.force)
        for o, d in data.items():
            if self.targets[o].path is None:
                sys.stdout.flush()
                sys.stdout.buffer.write(d)
                sys.stdout.flush()
        return [self.targets[o].given for o in data]


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def remove_stale_temps(folder: Path) -> None:
    """Remove temporary files of camtool runs that no longer exist (killed while writing)."""
    try:
        names = os.listdir(folder)
    except OSError:
        return
    for name in names:
        if not name.startswith(TEMP_PREFIX):
            continue
        pid = name[len(TEMP_PREFIX):].split(".", 1)[0]
        if pid.isdigit() and int(pid) != os.getpid() and not _pid_alive(int(pid)):
            try:
                os.unlink(folder / name)
            except OSError:
                pass


def _temp_name(target: Path) -> Path:
    return target.parent / f"{TEMP_PREFIX}{os.getpid()}.{secrets.token_hex(4)}.{target.name}"


def commit(files: list[tuple[Target, bytes]], force: bool) -> None:
    """Put every (target, data) in place or none: temporary files first, then links or renames,
    undone on failure."""
    temps: list[tuple[Target, Path]] = []
    done: list[tuple[Path, Path | None]] = []  # (target, backup of what it replaced, or None: created)
    umask = _umask()
    try:
        for folder in {t.file.parent for t, _ in files}:
            remove_stale_temps(folder)
        for t, d in files:
            tmp = _temp_name(t.file)
            temps.append((t, tmp))
            try:
                fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666 & ~umask)
                with os.fdopen(fd, "wb") as fh:
                    fh.write(d)
            except OSError as exc:
                raise BadInput(f"{t.label}: cannot write ({exc.strerror}); choose another file or folder") from None
        for t, tmp in temps:
            if force and os.path.lexists(t.file):
                st = os.lstat(t.file)
                if not stat.S_ISREG(st.st_mode):
                    raise BadInput(f"{t.label}: is no longer a regular file; nothing was written")
                backup = _temp_name(t.file)
                os.link(t.file, backup)
                done.append((t.file, backup))  # from here on, undoing puts the old file back
                os.replace(tmp, t.file)
            else:
                try:
                    os.link(tmp, t.file)  # fails if anything is at the path now
                except FileExistsError:
                    raise BadInput(f"{t.label}: file exists (written meanwhile by another run?); "
                                   "pass --force to overwrite it") from None
                except OSError as exc:
                    if exc.errno not in (errno.EPERM, errno.ENOTSUP, errno.EXDEV, errno.EMLINK):
                        raise
                    _exclusive_copy(tmp, t)  # a filesystem without hard links
                os.unlink(tmp)
                done.append((t.file, None))
    except BaseException:
        for target, saved in reversed(done):
            try:
                if saved is None:
                    os.unlink(target)
                elif os.path.samefile(target, saved):  # the replace never happened
                    os.unlink(saved)
                else:
                    os.replace(saved, target)
            except OSError:
                pass
        for _, tmp in temps:
            try:
                os.unlink(tmp)
            except OSError:
                pass
        raise
    for _, saved in done:
        if saved is not None:
            try:
                os.unlink(saved)
            except OSError:
                pass


def _exclusive_copy(tmp: Path, t: Target) -> None:
    """Create the target exclusively and copy the temporary file into it."""
    try:
        fd = os.open(t.file, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666 & ~_umask())
    except FileExistsError:
        raise BadInput(f"{t.label}: file exists; pass --force to overwrite it") from None
    with os.fdopen(fd, "wb") as fh, open(tmp, "rb") as src:
        fh.write(src.read())


def _umask() -> int:
    m = os.umask(0)
    os.umask(m)
    return m


def write_text(path: str | Path, text: str, force: bool = False, option: str = "output") -> Path:
    """Write `text` to one file (checked, then committed as above)."""
    out = Outputs(force, **{option: str(path)})
    out.write({option: text})
    return Path(path)
