"""The checks of the Python tests: each failure is printed and counted, and the script's exit
status says whether any failed."""
import sys

failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print("check failed: " + what, file=sys.stderr)


def finish():
    sys.exit(1 if failures else 0)
