"""The layers of README.md ("Layers"), checked: which part of the tree may include which.

    python3 Testing/check_layers.py SOURCE_DIR

Source/ is VTK-free, names no command-line flag, and its folders include only the floors below
them; Filters/ includes the
core but never the command line; Filters/Rendering/ builds on Filters/; only Apps/ sees
everything. Prints every include that breaks a rule and exits 1 if there is one."""
import os
import re
import sys

root = sys.argv[1]
# Each core folder and the core folders it may include (besides itself).
CORE = {
    "Core": set(),
    "Readers": {"Core"},
    "Features": {"Core"},
    "Segmentation": {"Core"},
    "Index": {"Core", "Readers", "Features", "Segmentation"},
    "Query": {"Core", "Readers", "Features", "Segmentation", "Index"},
    "Evaluation": {"Core", "Readers", "Features", "Segmentation", "Index", "Query"},
}
APPS = ("Common/", "Commands/", "Benchmarks/")
include = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
broken = []


def check(path, rule):
    with open(path, encoding="utf-8", errors="replace") as text:
        for number, line in enumerate(text, 1):
            match = include.match(line)
            if match:
                why = rule(match.group(1))
                if why:
                    broken.append("%s:%d: %s, found #include \"%s\"" % (
                        os.path.relpath(path, root), number, why, match.group(1)))


def sources(folder):
    for directory, _, names in os.walk(os.path.join(root, folder)):
        for name in sorted(names):
            if name.endswith((".h", ".cxx")):
                yield directory, os.path.join(directory, name)


for directory, path in sources("Source"):
    floor = os.path.relpath(directory, os.path.join(root, "Source")).split(os.sep)[0]
    allowed = CORE.get(floor, set())

    def core_rule(header, floor=floor, allowed=allowed):
        if header.startswith("vtk"):
            return "expected no VTK in Source/"
        if header.startswith(APPS):
            return "expected no command line in Source/"
        top = header.split("/")[0] if "/" in header else None
        if top in CORE and top != floor and top not in allowed:
            return "expected %s/ to include only %s" % (
                floor, ", ".join(sorted(allowed)) or "itself")
        return None
    check(path, core_rule)

# The core names a parameter by its key or property, never by a command-line flag: a string
# literal of code (not a comment) that starts with "--" is a flag.
flag = re.compile(r'"--[a-z]')
for directory, path in sources("Source"):
    with open(path, encoding="utf-8", errors="replace") as text:
        for number, line in enumerate(text, 1):
            code = line.split("//")[0]
            if flag.search(code):
                broken.append("%s:%d: expected the core to name keys, not flags, found %s" % (
                    os.path.relpath(path, root), number, code.strip()))

for directory, path in sources("Filters"):
    rendering = os.path.relpath(directory, root).startswith(os.path.join("Filters", "Rendering"))

    def filter_rule(header, rendering=rendering):
        if header.startswith(APPS):
            return "expected no command line in Filters/"
        if not rendering and header.startswith("vtkMocap") and os.path.exists(
                os.path.join(root, "Filters", "Rendering", header)):
            return "expected Mocap::Filters not to include Mocap::Rendering"
        return None
    check(path, filter_rule)

# What `mocap` links (MocapAppsCore, Apps/CMakeLists.txt) includes no VTK header, directly or
# through the Apps/ headers it includes: `mocap` starts without loading VTK.
apps = os.path.join(root, "Apps")
with open(os.path.join(apps, "CMakeLists.txt"), encoding="utf-8") as text:
    listed = re.search(r"add_library\(MocapAppsCore STATIC(.*?)\)", text.read(), re.S)
computing = listed.group(1).split() if listed else []
if not computing:
    broken.append("Apps/CMakeLists.txt: expected the sources of MocapAppsCore, found none")
seen = set()


def computing_rule(header):
    if header.startswith("vtk"):
        return "expected no VTK in what mocap links (MocapAppsCore)"
    local = os.path.join(apps, header)
    if os.path.exists(local) and local not in seen:
        seen.add(local)
        check(local, computing_rule)
    return None


for source in computing:
    check(os.path.join(apps, source), computing_rule)

for line in broken:
    print(line)
print("%d line%s break the layers" % (len(broken), "" if len(broken) == 1 else "s"))
sys.exit(1 if broken else 0)
