"""Every filter page says what its filter does: each property a page's table documents (its
first cell's names, its last cell the default) is one the wrapped class has, and a new instance
holds the default the page states; each property the class adds to VTK's own is documented."""
import glob
import math
import os
import re
import sys

import mocap
from vtkmodules.vtkCommonExecutionModel import vtkAlgorithm, vtkPolyDataAlgorithm
from checks import check, finish

source = sys.argv[1]
pages = sorted(glob.glob(os.path.join(source, "Documentation", "Filters", "vtkMocap*.md")))


def rows(text, page_class):
    """(class, names, default, methods) of each row of the page's property tables, whose header
    is `| property | meaning | default |`: a row's properties, or the methods it documents, of
    the class the page last named in bold (`**vtkMocapTrajectoryView** takes ...`)."""
    found, inside, owner = [], False, page_class
    for line in text.splitlines():
        named = re.match(r"\*\*(vtkMocap[A-Za-z]+)\*\*", line)
        if named:
            owner = named.group(1)
        if line.startswith("| property |"):
            inside = True
            continue
        if not line.startswith("|"):
            inside = False
            continue
        if not inside or line.startswith("|---"):
            continue
        cells = [cell.strip() for cell in line.strip().strip("|").split(" | ")]
        names = re.findall(r"`([A-Z][A-Za-z0-9]*)`", cells[0])
        methods = re.findall(r"`([A-Z][A-Za-z0-9]*)\(", cells[0])
        found.append((owner, names, cells[-1] if len(cells) > 2 else "", methods))
    return found


def stated(default, count):
    """The page's default(s) as values: the words before an explanation, split per property."""
    text = re.split(r"[:;(]| \(| = ", default)[0].strip()
    values = [v.strip() for v in re.split(r",\s+| x ", text)] if count > 1 else [text]
    return values if len(values) == count else None


def same(value, word, cls):
    """True when the instance's `value` is what the page's `word` says."""
    quoted = len(word) > 1 and word[0] == word[-1] and word[0] in '"`'
    if quoted and isinstance(value, str):
        return value == word[1:-1]  # a text, `Growth with the corpus`
    word = word.strip('`"')
    if word in ("none", "empty", ""):
        return value is None or value == "" or value == 0 or (
            isinstance(value, tuple) and len(value) == 0)
    if word in ("on", "off"):
        return bool(value) == (word == "on")
    if re.fullmatch(r"[A-Z][A-Z_0-9]+", word) and hasattr(cls, word):
        return value == getattr(cls, word)
    number = re.fullmatch(r"-?[0-9.]+(e-?[0-9]+)?", word.split(" ")[0])
    if number and isinstance(value, (int, float)):
        return math.isclose(float(value), float(number.group(0)), rel_tol=1e-9, abs_tol=1e-12)
    if re.fullmatch(r"[A-Z][A-Za-z0-9_.]*", word):
        return str(value) == word  # a bare value: A, B.lower
    return None  # words that describe the default (steel blue, the file name): not compared


def documented_on(cls):
    """The names the pages of `cls` and of its mocap base classes document: their tables' rows
    and every method the text names (`SetParameter(key, value)`)."""
    names = set()
    for each in cls.__mro__:
        for page in pages:
            with open(page) as text:
                words = text.read()
            for owner, properties, default, methods in rows(words, page_class(page)):
                if owner == each.__name__:
                    names |= set(properties)
            if page_class(page) == each.__name__:
                names |= {m[3:] if m.startswith(("Set", "Get")) else m
                          for m in re.findall(r"`([A-Z][A-Za-z0-9]*)\(", words)}
    return names


def page_class(page):
    return os.path.splitext(os.path.basename(page))[0]


base = {name for name in dir(vtkPolyDataAlgorithm) if name.startswith("Set")}
base |= {name for name in dir(vtkAlgorithm) if name.startswith("Set")}
compared = 0
classes = {name: [] for name in dir(mocap) if name.startswith("vtkMocap")}
for page in pages:
    with open(page) as text:
        for owner, names, default, methods in rows(text.read(), page_class(page)):
            classes.setdefault(owner, []).append((names, default, methods))
for name, documented in sorted(classes.items()):
    cls = getattr(mocap, name, None)
    check(cls is not None, "mocap.%s exists" % name)
    if cls is None:
        continue
    try:
        instance = cls()
    except TypeError:
        instance = None  # an abstract base (vtkMocapRenderedImage): its subclasses are checked
    for names, default, methods in documented:
        values = stated(default, len(names)) if names and not methods else None
        for k, prop in enumerate(names if not methods else []):
            check(hasattr(cls, "Get" + prop) or hasattr(cls, "Set" + prop),
                  "%s: %s is a property of the class" % (name, prop))
            getter = getattr(instance, "Get" + prop, None) if instance else None
            if getter is None or values is None or not default:
                continue
            try:
                value = getter()
            except TypeError:
                continue  # an indexed property (SetMoreExampleFrames(i, ...)), documented in words
            agrees = same(value, values[k], cls)
            compared += agrees is not None
            check(agrees is not False, "%s: a new instance's %s is %r, as the page says (%s)"
                  % (name, prop, value, values[k]))
        for method in methods:
            check(hasattr(cls, method), "%s: %s is a method of the class" % (name, method))
    known = documented_on(cls)
    own = {setter[3:] for setter in dir(cls) if setter.startswith("Set") and setter not in base}
    for prop in sorted(own):
        # SetModeToExact, SetQuirkVariantToFaithful: a documented property's spellings.
        if not any(prop == d or prop.startswith(d + "To") for d in known):
            check(False, "%s: Set%s is documented on its page" % (name, prop))
check(len(classes) >= 16, "every wrapped class was checked (%d)" % len(classes))
check(compared >= 60, "the pages' defaults were compared (%d)" % compared)
print("%d classes, %d defaults compared with the pages" % (len(classes), compared))

finish()
