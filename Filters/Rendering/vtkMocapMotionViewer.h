/*=========================================================================

  Program:   mocap
  Module:    vtkMocapMotionViewer.h

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
/**
 * @class   vtkMocapMotionViewer
 * @brief   an interactive window that plays skeleton sequences: a recording, or a query's hits
 *
 * Add one or more skeleton sequences (vtkMocapFeatureFilter's port 0, or any vtkMocapPolyData
 * sequence: the blocks of vtkMocapHitSequences) with a caption each; the viewer shows one at a
 * time on a ground grid: the skeleton at the current frame, coloured by its segment's feature
 * code (vtkMocapCodeColors, as in the plots), the root's trajectory in the codes' colours, the
 * features on at the frame beside it, and a time slider under it.
 *
 * Keys: space plays and pauses (looping at the sequence's frame rate, at most one frame a
 * timer tick of 1/30 s when rendering keeps up); Left and Right step a frame; Home and End jump
 * to the first and last frame; n and p (or Next and Prior) step to the next and previous
 * sequence (hit); q quits. The mouse turns, pans and zooms the camera (trackball).
 *
 * Everything the window does goes through the interactor's events, so a script or a test can
 * drive it without a user: set the interactor's key and invoke KeyPressEvent, invoke
 * TimerEvent for a tick, move the slider's representation and invoke its InteractionEvent.
 */
#ifndef vtkMocapMotionViewer_h
#define vtkMocapMotionViewer_h

#include "MocapRenderingModule.h" // For export macro
#include "vtkObject.h"

#include <memory> // For std::unique_ptr

class vtkAlgorithm;
class vtkPolyData;
class vtkRenderWindow;
class vtkRenderWindowInteractor;
class vtkRenderer;

class MOCAPRENDERING_EXPORT vtkMocapMotionViewer : public vtkObject
{
public:
  static vtkMocapMotionViewer* New();
  vtkTypeMacro(vtkMocapMotionViewer, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Adds a skeleton sequence shown under `caption`; returns its number. Sequences without
  /// `FeatureCode` point data are drawn in the code-0 grey and list no features.
  int AddSequence(vtkPolyData* sequence, const char* caption);
  /// Sequences added.
  int GetNumberOfSequences();

  ///@{
  /**
   * Window size in pixels. Default: 960 x 600.
   */
  vtkSetVector2Macro(Size, int);
  vtkGetVector2Macro(Size, int);
  ///@}

  ///@{
  /**
   * Whether the window shows the slider and the keys' help (an animation written to a file
   * leaves them out). Set before Initialize. Default: true.
   */
  vtkSetMacro(Controls, bool);
  vtkGetMacro(Controls, bool);
  vtkBooleanMacro(Controls, bool);
  ///@}

  /// Creates the window, its renderers, the slider and the interactor (offscreen for a
  /// screenshot when `offScreen`), and shows the first sequence's first frame; once (a second
  /// call keeps the window). False, with an error, without sequences or without an X display.
  bool Initialize(bool offScreen = false);

  ///@{
  /**
   * What is shown: the sequence and its frame (clamped; a new sequence starts at frame 0 and
   * keeps playing if it was).
   */
  void SetCurrentSequence(int sequence);
  int GetCurrentSequence() { return this->Sequence; }
  void SetCurrentFrame(long long frame);
  long long GetCurrentFrame() { return this->Frame; }
  long long GetNumberOfFrames();
  ///@}

  ///@{
  /**
   * Playback.
   */
  void Play();
  void Pause();
  bool GetPlaying() { return this->Playing; }
  /// One timer tick: while playing, the frames of 1/30 s further (at least one), looping.
  void Tick();
  ///@}

  /// What a key does (space, Left, Right, Home, End, n, p, Next, Prior): true when it is one
  /// of the viewer's keys. The interactor's key presses come here.
  bool PressKey(const char* keySym);

  /// The features on at the current frame, one per line ("none" when none is), as shown.
  std::string FeaturesOnText();
  /// The status line: caption, frame, time, segment, playing or paused, as shown.
  std::string StatusText();

  /// Renders the window (after Initialize).
  void Render();
  /// Runs the interactor's event loop until the window closes or q is pressed.
  void Start();

  vtkRenderWindow* GetRenderWindow();
  vtkRenderWindowInteractor* GetInteractor();
  /// The window's pixels (RGB) as an image source, current after each Render: a screenshot, or
  /// an animation's frames.
  vtkAlgorithm* GetImage();

protected:
  vtkMocapMotionViewer();
  ~vtkMocapMotionViewer() override;

  int Size[2] = { 960, 600 };
  int Sequence = 0;
  long long Frame = 0;
  bool Playing = false;
  bool Controls = true;

private:
  vtkMocapMotionViewer(const vtkMocapMotionViewer&) = delete;
  void operator=(const vtkMocapMotionViewer&) = delete;

  /// Rebuilds what the sequence draws (trajectory, camera, slider range).
  void ShowSequence();
  /// Updates the pose, its colour, the texts and the slider to the current frame.
  void ShowFrame();

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
