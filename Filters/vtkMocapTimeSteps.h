/*=========================================================================

  Program:   mocap
  Module:    vtkMocapTimeSteps.h

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
/**
 * @class   vtkMocapTimeSteps
 * @brief   time steps of skeleton sequences in VTK's pipeline: one per frame
 *
 * A source of skeleton sequences publishes `TIME_STEPS` (frame / rate, one per frame) and
 * `TIME_RANGE` in RequestInformation, as vtkGLTFReader does for its animations; asked for
 * `UPDATE_TIME_STEP`, it outputs that frame's pose: one point per joint, one line per bone (joint
 * to parent), that frame's point arrays and the sequence's field data, with `DATA_TIME_STEP`
 * set. Filters that need every frame (features over time, segmentation, queries) ask their
 * inputs for the whole sequence (WHOLE_SEQUENCE, a request key: the source runs again when what
 * it holds is a pose) whatever time they were asked for, and outputs that do not change with
 * time publish no time steps. A request without a time gets the whole sequence too, unless a pose
 * was asked for before: the pipeline keeps the last time requested. Not wrapped: helpers for the
 * filters.
 */
#ifndef vtkMocapTimeSteps_h
#define vtkMocapTimeSteps_h

#include "MocapFiltersModule.h" // For export macro
#include "vtkType.h"            // For vtkIdType

class vtkInformation;
class vtkInformationIntegerKey;
class vtkInformationVector;
class vtkPolyData;

class MOCAPFILTERS_EXPORT vtkMocapTimeSteps
{
public:
  /// Asked of a source: its whole sequence, whatever the time (1), or as the time says (absent).
  static vtkInformationIntegerKey* WHOLE_SEQUENCE();
  /// Of a data object: 1 when it is a whole sequence, not one frame's pose.
  static vtkInformationIntegerKey* DATA_WHOLE_SEQUENCE();

  /// Publishes the time of every frame, frame / rate, and their range on an output's information.
  static void Publish(vtkInformation* outInfo, vtkIdType frames, double rate);
  /// Removes the time steps the pipeline copied from the inputs: for outputs that do not change
  /// with time.
  static void Unpublish(vtkInformation* outInfo);
  /// Unpublish on every output port.
  static void UnpublishAll(vtkInformationVector* outputVector);
  /// Asks every input connection of `ports` ports for its whole sequence, whatever time the
  /// output was asked for (in RequestUpdateExtent).
  static void RequestWholeSequences(vtkInformationVector** inputVector, int ports);
  /// Withdraws that request once the inputs are there (in RequestData), so that another
  /// consumer of the same source may ask it for poses again.
  static void ReleaseWholeSequences(vtkInformationVector** inputVector, int ports);
  /// The frame shown at the time the output is asked for: the last frame starting at or before
  /// it, clamped to the sequence; -1 when no time is asked for.
  static vtkIdType RequestedFrame(vtkInformation* outInfo, vtkIdType frames, double rate);
  /// The frame count and rate of a skeleton sequence (vtkMocapPolyData), or false.
  static bool FramesOf(vtkPolyData* sequence, vtkIdType& frames, double& rate);
  /// Fills `pose` with frame `frame` of a skeleton sequence: its joints, its bones as lines, the
  /// frame's point arrays and the field data; DATA_TIME_STEP is the frame's time.
  static void ExtractPose(vtkPolyData* sequence, vtkIdType frame, vtkPolyData* pose);
  /// ExtractPose of the frame `outInfo` asks for, into `output`, when it asks for one and
  /// `wholeSequence` is false; else `sequence` whole. Returns the frame, or -1.
  static vtkIdType OutputAtRequestedTime(
    vtkInformation* outInfo, vtkPolyData* sequence, vtkPolyData* output, bool wholeSequence);
};

#endif
