/*=========================================================================

  Program:   mocap
  Module:    vtkMocapPolyData.h

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
/**
 * @class   vtkMocapPolyData
 * @brief   converts between core motions and VTK skeleton-sequence polydata
 *
 * A skeleton sequence is a vtkPolyData whose points are every joint's position in every frame,
 * frame-major (point id = frame * J + joint). Point data: `FrameIndex`, `JointIndex` (int).
 * Lines: one polyline per joint trajectory, in joint order. Field data: `JointNames`,
 * `JointRoles` (string per joint: the canonical roles it plays, comma-separated, or ""),
 * `JointParents` (int per joint, -1 for the root), `FrameRate` (double), `SourceFile` (string).
 * Documentation/DataModel.md describes the layout. Not wrapped: it speaks core types.
 */
#ifndef vtkMocapPolyData_h
#define vtkMocapPolyData_h

#include "MocapFiltersModule.h" // For export macro

#include "Core/Diagnostics.h" // For mocap::Diagnostics
#include "Core/Motion.h"      // For mocap::Motion

#include "vtkType.h" // For vtkIdType

#include <cstdint>
#include <string> // For std::string

class vtkDataArray;
class vtkFieldData;
class vtkPolyData;

class MOCAPFILTERS_EXPORT vtkMocapPolyData
{
public:
  /// Fills `output` (cleared first) with the motion's skeleton sequence, of frames [first, last]
  /// (-1: the last frame); `FrameIndex` counts from the motion's frame 0.
  static void FromMotion(
    const mocap::Motion& motion, vtkPolyData* output, int first = 0, int last = -1);

  /// Rebuilds a motion (skeleton names, parents, roles, rate, positions; no channel values) from a
  /// skeleton sequence. Reports what is missing or inconsistent and returns false.
  static bool ToMotion(vtkPolyData* input, mocap::Motion& motion, mocap::Diagnostics& diagnostics);

  /// Value `id` of a `FeatureCode` array: exact in the 64-bit integer arrays the filters write
  /// (vtkTypeUInt64Array, any 64 features), as rounded from any other array type.
  static std::uint64_t FeatureCode(vtkDataArray* codes, vtkIdType id);

  /// The first joint of a skeleton sequence's field data (`JointNames`, `JointRoles`) that plays
  /// the canonical role `roleOrName` (rankle, root) or has that name (RightFoot); -1 for none.
  static int FindJoint(vtkFieldData* fields, const std::string& roleOrName);
};

#endif
