#pragma once
/// \file
/// Reading and writing model files.
///
/// \par Format
/// The root is `<handexo version="1">`. Each child element is a registered component type
/// (`<Body name="..." mass="..."/>`) or `<include file="other.xml"/>`, which reads another model
/// file (path relative to the including file) in place (a file whose extension a registered
/// IncludeFormat claims, an `.osim`, is read by that format: Registry.h), or `<set parameter="COMPONENT.ATTRIBUTE"
/// value="..."/>`, which changes an attribute of a component defined above it (in this file or
/// one read before it), as `handexo run --set` would: a file of `<set>`s is an overlay that a
/// study includes after its components (a calibration, a tuned controller). Attributes are SI; an
/// angle attribute
/// `X` may be given in degrees as `X_deg` instead. Every problem is reported as
/// `FILE:LINE: error: COMPONENT 'NAME': message`; several are collected before reading stops.

#include <string>

#include "handexo/base/ModelSpec.h"
#include "handexo/base/Registry.h"

namespace handexo {

/// The file format version this build reads and writes.
constexpr int kModelFileVersion = 1;

/// Reads a model file and everything it includes. Throws InputError.
ModelSpec readModelFile(const std::string& path, const Registry& registry);
/// Reads a model from text; `fileName` is used in messages and to resolve includes.
ModelSpec readModelString(const std::string& xml, const Registry& registry,
                          const std::string& fileName = "<string>");

/// Writes `spec` as one self-contained file (includes are flattened; angles in rad; attributes
/// equal to their defaults are left out). Reading the result gives an equal spec.
std::string writeModelXml(const ModelSpec& spec, const Registry& registry);
/// writeModelXml to `path`, atomically.
void writeModelFile(const ModelSpec& spec, const Registry& registry, const std::string& path);

}  // namespace handexo
