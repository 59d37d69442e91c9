/*=========================================================================

  Program:   mocap
  Module:    vtkMocapReader.h

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
/**
 * @class   vtkMocapReader
 * @brief   reads a BVH, ASF/AMC, FBX, glTF/GLB or Collada recording into a skeleton sequence
 *
 * vtkMocapReader is a source producing the skeleton-sequence vtkPolyData described in
 * vtkMocapPolyData (all frames at once; `FrameRate` in field data). It publishes a time step
 * per frame (vtkMocapTimeSteps: `TIME_STEPS`, `TIME_RANGE`); asked for one (`UPDATE_TIME_STEP`,
 * as an animation or vtkAlgorithm::UpdateTimeStep asks), it outputs that frame's pose, joints
 * and bones, unless WholeSequence is on. Joint positions come from
 * forward kinematics (BVH, ASF/AMC) or the scene's animation (FBX, glTF, Collada, through
 * assimp), in file units and file axes. Canonical body roles are mapped automatically on any
 * humanoid rig (built-in conventions, joint names, then topology), then by the `mocap.roles`
 * beside the file and the RoleMapFileName; a file that an Index holds keeps the roles it was
 * indexed with.
 * Malformed files raise one error naming the file, the line and what was expected, and set
 * the error code to vtkErrorCode::FileFormatError.
 */
#ifndef vtkMocapReader_h
#define vtkMocapReader_h

#include "MocapFiltersModule.h" // For export macro
#include "vtkNew.h"             // For vtkNew
#include "vtkPolyData.h"        // For the sequence read
#include "vtkPolyDataAlgorithm.h"

#include <string> // For std::string

class vtkMocapIndex;

namespace mocap
{
struct InputLimits;
struct LoadOptions;
}

class MOCAPFILTERS_EXPORT vtkMocapReader : public vtkPolyDataAlgorithm
{
public:
  static vtkMocapReader* New();
  vtkTypeMacro(vtkMocapReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The motion file: `.bvh`, `.amc`, `.fbx`, `.glb`, `.gltf` or `.dae` (any letter case).
   * Default: none.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * The ASF skeleton of an AMC file. When empty (the default), the ASF is found beside the AMC
   * by subject prefix (`HDM_bd_*.amc` -> `HDM_bd.asf`, `07_01-walk.amc` -> `07-*.asf`), looking
   * in the AMC's folder, its parent, its grandparent and an `asf` folder in each. Ignored for BVH.
   */
  vtkSetStringMacro(SkeletonFileName);
  vtkGetStringMacro(SkeletonFileName);
  ///@}

  ///@{
  /**
   * Frame rate override in Hz. 0 (the default) uses the BVH `Frame Time`, or 120 Hz for AMC,
   * which carries no rate. Any other value must lie from 1 to MaximumFrameRate, as
   * `--frame-rate` must: a negative or NaN rate is refused when the file is read.
   */
  vtkSetMacro(FrameRate, double);
  vtkGetMacro(FrameRate, double);
  ///@}

  ///@{
  /**
   * The frames to output, 0-based and inclusive (`mocap view FILE:START-END`); LastFrame -1 is
   * the last frame. The output's `FrameIndex` keeps the recording's numbers. Frames beyond the
   * recording are an error naming them and its length. Defaults: 0 and -1 (all of it).
   */
  vtkSetMacro(FirstFrame, int);
  vtkGetMacro(FirstFrame, int);
  vtkSetMacro(LastFrame, int);
  vtkGetMacro(LastFrame, int);
  ///@}

  ///@{
  /**
   * When on, the whole sequence is output at any requested time, and no time steps are
   * published. Default: off (a request without a time gets the whole sequence; one with a time
   * gets that frame's pose).
   */
  vtkSetMacro(WholeSequence, bool);
  vtkGetMacro(WholeSequence, bool);
  vtkBooleanMacro(WholeSequence, bool);
  ///@}

  ///@{
  /**
   * A role-map text file (`role joint name` per line, `#` comments, `[pattern]` sections)
   * applied over the automatic roles. Default: none.
   */
  vtkSetStringMacro(RoleMapFileName);
  vtkGetStringMacro(RoleMapFileName);
  ///@}

  ///@{
  /**
   * Which character to read of a scene (FBX, glTF, Collada) that holds several, numbered from 0
   * in scene order; reading one warns naming the others (`--skeleton-index`). An index past the
   * last is an error. Default: 0.
   */
  vtkSetMacro(SkeletonIndex, int);
  vtkGetMacro(SkeletonIndex, int);
  ///@}

  ///@{
  /**
   * An index: when FileName is one of its documents, the file is read with the skeleton (ASF)
   * and the roles it was indexed with, and RoleMapFileName is ignored. Default: none.
   */
  virtual void SetIndex(vtkMocapIndex* index);
  vtkGetObjectMacro(Index, vtkMocapIndex);
  ///@}

  /**
   * How the last read mapped its roles: "cmu-bvh", "inferred (names)", "role-map", ...
   */
  const char* GetRoleConvention() { return this->RoleConvention.c_str(); }

  /**
   * Why the last read mapped `role` ("lknee") to its joint, or why to none.
   */
  const char* GetRoleRule(const char* role);

  ///@{
  /**
   * Input limits (Documentation/Readers.md, "Input limits"): a file asking for more is refused
   * with an error naming the limit, before anything is allocated for it. Defaults: 2048 MiB,
   * 10000 joints, nesting 1000 deep, 10^7 frames, 10^8 joints times frames, 32 bytes of motion
   * per byte of file (past 64 MiB), frame rates up to 10000 Hz (1 Hz is the fixed minimum), and
   * 600 s for a scene's (FBX, glTF, Collada) reader process to answer. Each has the range of
   * its command-line option (`--max-joints` 1 to 1000000, ...: the core's InputRanges); a value
   * outside is not clamped but refused when the file is read, naming the property.
   */
  vtkSetMacro(MaximumFileMiB, vtkIdType);
  vtkGetMacro(MaximumFileMiB, vtkIdType);
  vtkSetMacro(MaximumJoints, int);
  vtkGetMacro(MaximumJoints, int);
  vtkSetMacro(MaximumNestingDepth, int);
  vtkGetMacro(MaximumNestingDepth, int);
  vtkSetMacro(MaximumFrames, vtkIdType);
  vtkGetMacro(MaximumFrames, vtkIdType);
  vtkSetMacro(MaximumJointFrames, vtkIdType);
  vtkGetMacro(MaximumJointFrames, vtkIdType);
  vtkSetMacro(MaximumExpansion, int);
  vtkGetMacro(MaximumExpansion, int);
  vtkSetMacro(MaximumFrameRate, double);
  vtkGetMacro(MaximumFrameRate, double);
  vtkSetMacro(MaximumSceneSeconds, double);
  vtkGetMacro(MaximumSceneSeconds, double);
  ///@}

#ifndef __VTK_WRAP__
  ///@{
  /**
   * All the input limits at once, as the core holds them (C++ only). Limits whose Naming is
   * by key with a KeyPrefix (the command line's "--") are named so in messages; otherwise
   * messages name this reader's properties (MaximumFrames).
   */
  void SetInputLimits(const mocap::InputLimits& limits);
  mocap::InputLimits GetInputLimits() const;
  ///@}

  /**
   * How the next read will read (C++ only): the skeleton, rate, character, role map and limits
   * as the core's LoadOptions (ReadParameters.h, InputLimitParameters.h name their properties),
   * without the file.
   */
  mocap::LoadOptions GetLoadOptions() const;
#endif

protected:
  vtkMocapReader();
  ~vtkMocapReader() override;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  // Reads the file into Sequence unless it was read since the last change; false on errors.
  bool ReadSequence();

  char* FileName = nullptr;
  bool WholeSequence = false;
  int FirstFrame = 0;
  int LastFrame = -1;
  char* SkeletonFileName = nullptr;
  double FrameRate = 0.0;
  char* RoleMapFileName = nullptr;
  int SkeletonIndex = 0;
  vtkMocapIndex* Index = nullptr;
  std::string RoleConvention;
  std::string RoleRules[24];
  vtkIdType MaximumFileMiB;
  int MaximumJoints;
  int MaximumNestingDepth;
  vtkIdType MaximumFrames;
  vtkIdType MaximumJointFrames;
  int MaximumExpansion;
  double MaximumFrameRate;
  double MaximumSceneSeconds;
  std::string LimitKeyPrefix; // SetInputLimits: how its caller spells keys; empty: properties
  // The sequence read last, kept between the information and data passes.
  vtkNew<vtkPolyData> Sequence;
  vtkTimeStamp SequenceTime;

private:
  vtkMocapReader(const vtkMocapReader&) = delete;
  void operator=(const vtkMocapReader&) = delete;
};

#endif
