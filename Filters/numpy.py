"""numpy arrays of mocap's VTK outputs: positions, features, codes, segments and hits.

Each function takes the data object a mocap filter outputs, or the algorithm itself (updated
first, through mocap.update: a failure raises mocap.MocapError). Where VTK holds the values in
one contiguous array the result is a view of VTK's memory, no copy (numpy keeps the VTK array
alive); what VTK keeps in several arrays (one per feature) is stacked into a new one.

    import mocap, mocap.numpy
    walk = mocap.read("../shared/data/cmu-amc/amc/07_01-walk.amc")
    mocap.numpy.positions(walk).shape          # (316, 31, 3): frames, joints, xyz
"""
import numpy as np
from vtkmodules.util import numpy_support


def _output(source, port=0):
    """The data object of `source`: itself, or an algorithm's output on `port`, updated."""
    if hasattr(source, "GetOutputDataObject"):
        from . import update
        update(source)
        return source.GetOutputDataObject(port)
    return source


def _joint_count(sequence):
    names = sequence.GetFieldData().GetAbstractArray("JointNames")
    if names is None or names.GetNumberOfValues() == 0:
        raise ValueError("expected a skeleton sequence (field data JointNames), found none")
    return names.GetNumberOfValues()


def joint_names(source):
    """The joints' names of a skeleton sequence or pose, in point order within a frame."""
    names = _output(source).GetFieldData().GetAbstractArray("JointNames")
    return [names.GetValue(j) for j in range(names.GetNumberOfValues())]


def positions(source):
    """Joint positions as a (frames, joints, 3) array, a view of the points (a pose: 1 frame)."""
    sequence = _output(source)
    joints = _joint_count(sequence)
    points = numpy_support.vtk_to_numpy(sequence.GetPoints().GetData())
    return points.reshape(-1, joints, 3)


def table(source, port=0):
    """A vtkTable's columns by name: numeric columns as views, string columns as str arrays."""
    data = _output(source, port)
    columns = {}
    for c in range(data.GetNumberOfColumns()):
        column = data.GetColumn(c)
        if column.IsNumeric():
            columns[column.GetName()] = numpy_support.vtk_to_numpy(column)
        else:
            columns[column.GetName()] = np.array(
                [column.GetValue(r) for r in range(column.GetNumberOfValues())], dtype=str)
    return columns


def _frame_table(source):
    if hasattr(source, "GetFrameTable"):
        return _output(source, 1)
    return source


def features(source):
    """The feature bits of vtkMocapFeatureFilter (or its frame table, port 1) as a (frames, n)
    bool array, with the n feature identifiers in code order: (bits, ids)."""
    frames = _frame_table(source)
    ids = frames.GetFieldData().GetAbstractArray("FeatureIds")
    if ids is None:
        raise ValueError("expected vtkMocapFeatureFilter's frame table (FeatureIds), found none")
    names = [ids.GetValue(i) for i in range(ids.GetNumberOfValues())]
    bits = np.empty((frames.GetNumberOfRows(), len(names)), dtype=bool)
    for i, name in enumerate(names):
        bits[:, i] = numpy_support.vtk_to_numpy(frames.GetColumnByName(name)) != 0
    return bits, names


def codes(source):
    """Each frame's feature code (uint64, exact for 64 features), a view of the frame table."""
    return numpy_support.vtk_to_numpy(_frame_table(source).GetColumnByName("FeatureCode"))


def segments(source):
    """vtkMocapSegmentationFilter's segment table (port 1) as arrays by column name."""
    if hasattr(source, "GetSegmentTable"):
        return table(source, 1)
    return table(source)


def hits(source):
    """vtkMocapQueryFilter's hit table as arrays by column name (Document as str)."""
    return table(source)
