"""What the tool tests share: check() prints one named result and records a failure, finish() prints
the count and exits non-zero when any check failed."""
import sys

failures = []
passed = []


def check(name, ok, detail=""):
    print(f"{'ok' if ok else 'FAIL'}: {name} ({detail})")
    (passed if ok else failures).append(name)


def finish():
    print(f"{len(passed)} passed, {len(failures)} failed" + (": " + ", ".join(failures) if failures else ""))
    sys.exit(1 if failures else 0)
