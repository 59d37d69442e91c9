"""Python conveniences over the mocap algorithms that raise instead of logging.

A failed VTK Update() leaves an empty output and an error in VTK's log; these run the
algorithm and raise MocapError carrying the core's message (`path:line: expected ...,
found ...`).
"""
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING


class MocapError(RuntimeError):
    """A mocap algorithm failed; the message is the core's, naming the file and what was
    expected."""


def _message(text):
    # vtkErrorMacro's text: "ERROR: In FILE, line N\nClass (0x...): MESSAGE\n\n".
    text = text.strip()
    marker = text.find("): ")
    return text[marker + 3:] if marker >= 0 else text


def _pipeline(algorithm):
    """`algorithm` and every algorithm upstream of it, each once."""
    found, pending = [], [algorithm]
    while pending:
        current = pending.pop()
        if any(current is seen for seen in found):
            continue
        found.append(current)
        for port in range(current.GetNumberOfInputPorts()):
            for connection in range(current.GetNumberOfInputConnections(port)):
                pending.append(current.GetInputConnection(port, connection).GetProducer())
    return found


def update(algorithm, time=None):
    """Updates `algorithm` (at `time`, if given) and returns it; raises MocapError with the
    first error it or any algorithm upstream reported (a reader that failed, not only the
    algorithm asked for: a filter given nothing would otherwise return an empty table)."""
    errors = []

    @calldata_type(VTK_STRING)
    def observe(caller, event, text):
        errors.append(_message(text))

    pipeline = _pipeline(algorithm)
    watched = pipeline + [each.GetExecutive() for each in pipeline]
    tags = [obj.AddObserver(vtkCommand.ErrorEvent, observe) for obj in watched]
    try:
        if time is None:
            algorithm.Update()
        else:
            algorithm.UpdateTimeStep(time)
    finally:
        for obj, tag in zip(watched, tags):
            obj.RemoveObserver(tag)
    if errors:
        raise MocapError(errors[0])
    for each in pipeline:
        if hasattr(each, "GetErrorCode") and each.GetErrorCode() != 0:
            raise MocapError(type(each).__name__ + " failed")
    return algorithm


def _configured(algorithm, properties):
    for name, value in properties.items():
        setter = getattr(algorithm, "Set" + name, None)
        if setter is None:
            raise AttributeError(type(algorithm).__name__ + " has no property " + name)
        setter(value)
    return algorithm


def read(path, **properties):
    """The skeleton sequence of a recording (vtkMocapReader; properties by name, e.g.
    SkeletonFileName="07.asf"); raises MocapError when the file cannot be read."""
    from .MocapFilters import vtkMocapReader
    reader = _configured(vtkMocapReader(), properties)
    reader.SetFileName(path)
    return update(reader).GetOutput()


def compute_features(sequence, **properties):
    """vtkMocapFeatureFilter on a sequence (a vtkPolyData or an algorithm), updated: its
    output is the featured sequence, GetFrameTable() the per-frame table."""
    from .MocapFilters import vtkMocapFeatureFilter
    features = _configured(vtkMocapFeatureFilter(), properties)
    if hasattr(sequence, "GetOutputPort"):
        features.SetInputConnection(sequence.GetOutputPort())
    else:
        features.SetInputData(sequence)
    return update(features)


def segment(featured):
    """vtkMocapSegmentationFilter on vtkMocapFeatureFilter's output, updated."""
    from .MocapFilters import vtkMocapSegmentationFilter
    segmentation = vtkMocapSegmentationFilter()
    segmentation.SetInputConnection(featured.GetOutputPort())
    return update(segmentation)


def query(index, example, **properties):
    """vtkMocapQueryFilter of an example sequence against a vtkMocapIndex, updated: its output
    is the hit table."""
    from .MocapFilters import vtkMocapQueryFilter
    search = _configured(vtkMocapQueryFilter(), properties)
    search.SetIndex(index)
    if hasattr(example, "GetOutputPort"):
        search.SetInputConnection(example.GetOutputPort())
    else:
        search.SetInputData(example)
    return update(search)
