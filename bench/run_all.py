"""Every benchmark of bench/, one after the other, each as its own process, then a table.

    python bench/run_all.py [NAME ...]      (default: all; NAME without .py, e.g. fitting batch)

Each script prints its own figures (ratios against a baseline run in the same process); the
table at the end gives each script's wall time and exit status. bench/barrel_survey.py is left
out unless named (it surveys designs rather than measuring speed).
"""

import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
SKIP = {"run_all", "timing", "barrel_survey"}


def main() -> int:
    names = sys.argv[1:] or sorted(p.stem for p in HERE.glob("*.py") if p.stem not in SKIP)
    rows = []
    for name in names:
        script = HERE / f"{name}.py"
        if not script.is_file():
            print(f"no benchmark {name} in {HERE}", file=sys.stderr)
            return 2
        print(f"==> python bench/{name}.py", flush=True)
        t = time.perf_counter()
        code = subprocess.run([sys.executable, str(script)], cwd=HERE.parent).returncode
        rows.append((name, time.perf_counter() - t, code))
        print(flush=True)
    print(f"{'benchmark':22s} {'wall s':>8s}  exit")
    for name, seconds, code in rows:
        print(f"{name:22s} {seconds:8.1f}  {code}")
    return max((code for _, _, code in rows), default=0)


if __name__ == "__main__":
    sys.exit(main())
