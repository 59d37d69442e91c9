"""Every C++ file of the tree formatted as .clang-format says.

    python3 Testing/check_format.py SOURCE_DIR [CLANG_FORMAT]

Prints the files clang-format would change and exits 1 if there is one."""
import os
import subprocess
import sys

root = sys.argv[1]
tool = sys.argv[2] if len(sys.argv) > 2 else "clang-format"
files = []
for folder in ("Source", "Filters", "Apps", "Testing"):
    for directory, _, names in os.walk(os.path.join(root, folder)):
        files += [os.path.join(directory, name) for name in sorted(names)
                  if name.endswith((".h", ".cxx"))]
# One run over every file; each violation is reported as "path:line:col: error: ...".
run = subprocess.run([tool, "--dry-run", "--Werror", "--style=file"] + files,
                     capture_output=True, text=True)
unformatted = sorted({os.path.relpath(line.split(":")[0], root)
                      for line in run.stderr.splitlines() if ": error: " in line})
if run.returncode != 0 and not unformatted:
    print(run.stderr)
    sys.exit(1)
for path in unformatted:
    print("not formatted: " + path + " (run: clang-format -i " + path + ")")
print("%d of %d files not formatted" % (len(unformatted), len(files)))
sys.exit(1 if unformatted else 0)
