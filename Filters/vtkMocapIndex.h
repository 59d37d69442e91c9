/*=========================================================================

  Program:   mocap
  Module:    vtkMocapIndex.h

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
/**
 * @class   vtkMocapIndex
 * @brief   an inverted-list index of motion files, to build, save, load and extend
 *
 * vtkMocapIndex holds the core's MotionDatabase: a document table and one inverted index per
 * feature group. Configure the groups (FeatureSet, Groups, QuirkVariant) before the first
 * AddPath; Load replaces everything with a saved index. vtkMocapQueryFilter queries it.
 * Errors go through vtkErrorMacro; methods return 1 on success, 0 on failure.
 */
#ifndef vtkMocapIndex_h
#define vtkMocapIndex_h

#include "MocapFiltersModule.h" // For export macro
#include "vtkObject.h"

#include <memory>  // For std::unique_ptr
#include <string>  // For std::string
#include <utility> // For std::pair
#include <vector>  // For std::vector

namespace mocap
{
class Diagnostics;
class MotionDatabase;
}

class MOCAPFILTERS_EXPORT vtkMocapIndex : public vtkObject
{
public:
  static vtkMocapIndex* New();
  vtkTypeMacro(vtkMocapIndex, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Feature set of the default groups, "A" or "B". Default: "A".
   */
  vtkSetStringMacro(FeatureSet);
  vtkGetStringMacro(FeatureSet);
  ///@}

  ///@{
  /**
   * ';'-separated feature groups, each a group name (A.lower) or comma-separated features, at
   * most 16 each. Default: none (the set's lower, upper and mix groups).
   */
  vtkSetStringMacro(Groups);
  vtkGetStringMacro(Groups);
  ///@}

  ///@{
  /**
   * 0 body-relative, 1 faithful (features A10, A11, A27). Default: 0.
   */
  vtkSetClampMacro(QuirkVariant, int, 0, 1);
  vtkGetMacro(QuirkVariant, int);
  ///@}

  ///@{
  /**
   * A role map applied over the automatic roles of every file AddPath reads (after the
   * `mocap.roles` beside a file): `role joint name` lines, `[pattern]` sections for some files
   * (Documentation/Readers.md, "Roles"). The roles each document was indexed with are stored,
   * so queries, galleries and readers given this index reuse them. Default: none.
   */
  vtkSetStringMacro(RoleMapFileName);
  vtkGetStringMacro(RoleMapFileName);
  ///@}

  /**
   * Indexes a motion file or, recursively, a folder (new paths only). The first call sets up
   * the groups from the properties. A file that cannot be indexed (malformed, an AMC without its
   * ASF, a skeleton whose roles cannot be found) is skipped with a warning and listed by
   * GetSkippedFile; the rest are indexed.
   */
  int AddPath(const char* path);

  ///@{
  /**
   * The files the last AddPath skipped, and why (`path:line: expected ..., found ...`).
   */
  int GetNumberOfSkippedFiles();
  const char* GetSkippedFile(int file);
  const char* GetSkippedReason(int file);
  ///@}

  ///@{
  /**
   * The roles a document was indexed with: the convention or rule that mapped them
   * ("cmu-bvh", "inferred (names)", "role-map", ...), and a role's joint ("lknee" ->
   * "LeftLeg"; empty when unmapped or unknown).
   */
  const char* GetDocumentRoleConvention(vtkIdType document);
  const char* GetDocumentRoleJoint(vtkIdType document, const char* role);
  ///@}

  /**
   * Saves to an index file (temporary name, then renamed).
   */
  int Save(const char* fileName);

  /**
   * Replaces the index with a saved one; the properties follow the file's groups.
   */
  int Load(const char* fileName);

#ifndef __VTK_WRAP__
  /**
   * Load for C++ callers that report errors themselves: no vtkErrorMacro, the error goes to
   * `diagnostics`. Not wrapped.
   */
  int Load(const char* fileName, mocap::Diagnostics& diagnostics);
#endif

  /**
   * Forgets every document and group.
   */
  void Reset();

  vtkIdType GetNumberOfDocuments();
  const char* GetDocumentPath(vtkIdType document);
  vtkIdType GetNumberOfFrames();
  int GetNumberOfGroups();
  const char* GetGroupName(int group);
  vtkIdType GetNumberOfSegments(int group);

  /**
   * The core database, for C++ callers (not wrapped). Null before the first AddPath or Load.
   */
  const mocap::MotionDatabase* GetDatabase() const;

protected:
  vtkMocapIndex();
  ~vtkMocapIndex() override;

  char* FeatureSet = nullptr;
  char* Groups = nullptr;
  int QuirkVariant = 0;
  char* RoleMapFileName = nullptr;

private:
  vtkMocapIndex(const vtkMocapIndex&) = delete;
  void operator=(const vtkMocapIndex&) = delete;

  bool EnsureConfigured();
  std::unique_ptr<mocap::MotionDatabase> Database;
  std::vector<std::pair<std::string, std::string>> Skipped;
};

#endif
