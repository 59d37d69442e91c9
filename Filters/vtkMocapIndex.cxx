/*=========================================================================

  Program:   mocap
  Module:    vtkMocapIndex.cxx

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
#include "vtkMocapIndex.h"

#include "vtkObjectFactory.h"

#include "Index/IndexBuilder.h"
#include "Index/IndexFile.h"

vtkStandardNewMacro(vtkMocapIndex);

//------------------------------------------------------------------------------
vtkMocapIndex::vtkMocapIndex()
{
  this->SetFeatureSet("A");
}

//------------------------------------------------------------------------------
vtkMocapIndex::~vtkMocapIndex()
{
  this->SetFeatureSet(nullptr);
  this->SetGroups(nullptr);
  this->SetRoleMapFileName(nullptr);
}

//------------------------------------------------------------------------------
void vtkMocapIndex::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FeatureSet: " << (this->FeatureSet ? this->FeatureSet : "(none)") << "\n";
  os << indent << "Groups: " << (this->Groups ? this->Groups : "(default)") << "\n";
  os << indent << "QuirkVariant: " << this->QuirkVariant << "\n";
  os << indent << "RoleMapFileName: " << (this->RoleMapFileName ? this->RoleMapFileName : "(none)")
     << "\n";
  os << indent << "NumberOfDocuments: " << this->GetNumberOfDocuments() << "\n";
  for (int g = 0; g < this->GetNumberOfGroups(); ++g)
  {
    os << indent << "Group " << this->GetGroupName(g) << ": " << this->GetNumberOfSegments(g)
       << " segments\n";
  }
}

//------------------------------------------------------------------------------
bool vtkMocapIndex::EnsureConfigured()
{
  if (this->Database)
  {
    return true;
  }
  const char set = this->FeatureSet && *this->FeatureSet == 'B' ? 'B' : 'A';
  const std::vector<std::string> groups =
    mocap::MotionDatabase::ParseGroups(this->Groups ? this->Groups : "", set);
  auto database = std::make_unique<mocap::MotionDatabase>();
  mocap::Diagnostics diagnostics;
  if (!database->Configure(groups, set,
        this->QuirkVariant ? mocap::QuirkVariant::Faithful : mocap::QuirkVariant::BodyRelative,
        diagnostics))
  {
    vtkErrorMacro(<< diagnostics.FirstError());
    return false;
  }
  this->Database = std::move(database);
  return true;
}

//------------------------------------------------------------------------------
int vtkMocapIndex::AddPath(const char* path)
{
  if (!path || !this->EnsureConfigured())
  {
    return 0;
  }
  mocap::IndexBuildOptions options;
  options.Paths = { path };
  options.Load.RoleMapPath = this->RoleMapFileName ? this->RoleMapFileName : "";
  mocap::IndexBuildReport report;
  mocap::Diagnostics diagnostics;
  if (!mocap::AddMotionFiles(*this->Database, options, report, diagnostics))
  {
    vtkErrorMacro(<< diagnostics.FirstError());
    return 0;
  }
  this->Skipped.clear();
  for (const mocap::SkippedFile& skipped : report.Skipped)
  {
    vtkWarningMacro(<< "skipped " << skipped.Reason);
    this->Skipped.emplace_back(skipped.Path, skipped.Reason);
  }
  this->Modified();
  return 1;
}

//------------------------------------------------------------------------------
int vtkMocapIndex::Save(const char* fileName)
{
  mocap::Diagnostics diagnostics;
  if (!fileName || !this->EnsureConfigured() ||
    !mocap::SaveDatabase(*this->Database, fileName, diagnostics))
  {
    vtkErrorMacro(<< (fileName ? diagnostics.FirstError() : "a file name is required"));
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkMocapIndex::Load(const char* fileName)
{
  mocap::Diagnostics diagnostics;
  if (!this->Load(fileName, diagnostics))
  {
    vtkErrorMacro(<< diagnostics.FirstError());
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkMocapIndex::Load(const char* fileName, mocap::Diagnostics& diagnostics)
{
  auto database = std::make_unique<mocap::MotionDatabase>();
  if (!fileName)
  {
    diagnostics.Error("index", 0, "expected an index file name, found none");
    return 0;
  }
  if (!mocap::LoadDatabase(fileName, *database, diagnostics))
  {
    return 0;
  }
  this->Database = std::move(database);
  this->QuirkVariant = this->Database->Variant == mocap::QuirkVariant::Faithful ? 1 : 0;
  std::string groups;
  for (const mocap::FeatureGroupIndex& group : this->Database->Groups)
  {
    groups += (groups.empty() ? "" : ";") + group.Name;
  }
  this->SetGroups(groups.c_str());
  this->Modified();
  return 1;
}

//------------------------------------------------------------------------------
void vtkMocapIndex::Reset()
{
  this->Database.reset();
  this->Modified();
}

//------------------------------------------------------------------------------
vtkIdType vtkMocapIndex::GetNumberOfDocuments()
{
  return this->Database ? static_cast<vtkIdType>(this->Database->Documents.size()) : 0;
}

//------------------------------------------------------------------------------
const char* vtkMocapIndex::GetDocumentPath(vtkIdType document)
{
  return document >= 0 && document < this->GetNumberOfDocuments()
    ? this->Database->Documents[document].Path.c_str()
    : nullptr;
}

//------------------------------------------------------------------------------
vtkIdType vtkMocapIndex::GetNumberOfFrames()
{
  return this->Database ? this->Database->FrameCount() : 0;
}

//------------------------------------------------------------------------------
int vtkMocapIndex::GetNumberOfGroups()
{
  return this->Database ? static_cast<int>(this->Database->Groups.size()) : 0;
}

//------------------------------------------------------------------------------
const char* vtkMocapIndex::GetGroupName(int group)
{
  return group >= 0 && group < this->GetNumberOfGroups()
    ? this->Database->Groups[group].Name.c_str()
    : nullptr;
}

//------------------------------------------------------------------------------
vtkIdType vtkMocapIndex::GetNumberOfSegments(int group)
{
  return group >= 0 && group < this->GetNumberOfGroups()
    ? static_cast<vtkIdType>(this->Database->Groups[group].Index.SegmentCount())
    : 0;
}

//------------------------------------------------------------------------------
const mocap::MotionDatabase* vtkMocapIndex::GetDatabase() const
{
  return this->Database.get();
}

//------------------------------------------------------------------------------
int vtkMocapIndex::GetNumberOfSkippedFiles()
{
  return static_cast<int>(this->Skipped.size());
}

//------------------------------------------------------------------------------
const char* vtkMocapIndex::GetSkippedFile(int file)
{
  return file >= 0 && file < this->GetNumberOfSkippedFiles() ? this->Skipped[file].first.c_str()
                                                             : nullptr;
}

//------------------------------------------------------------------------------
const char* vtkMocapIndex::GetSkippedReason(int file)
{
  return file >= 0 && file < this->GetNumberOfSkippedFiles() ? this->Skipped[file].second.c_str()
                                                             : nullptr;
}

//------------------------------------------------------------------------------
const char* vtkMocapIndex::GetDocumentRoleConvention(vtkIdType document)
{
  if (!this->Database || document < 0 ||
    document >= static_cast<vtkIdType>(this->Database->Documents.size()))
  {
    return nullptr;
  }
  const auto& roles = this->Database->Documents[document].Roles;
  return roles ? roles->Convention.c_str() : "";
}

//------------------------------------------------------------------------------
const char* vtkMocapIndex::GetDocumentRoleJoint(vtkIdType document, const char* role)
{
  const std::optional<mocap::Role> parsed =
    role ? mocap::RoleFromName(role) : std::optional<mocap::Role>();
  if (!parsed || !this->GetDocumentRoleConvention(document))
  {
    return nullptr;
  }
  const auto& roles = this->Database->Documents[document].Roles;
  return roles ? roles->Joints[static_cast<int>(*parsed)].c_str() : "";
}
