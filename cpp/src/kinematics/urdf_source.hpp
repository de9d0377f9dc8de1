#pragma once
// Reading a URDF safely: the file or text checked before the XML parser sees it, and urdfdom's
// parse with its console messages captured into our error.

#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <string>

namespace timejerk {

// The URDF text of `source` (XML text, or a path to a regular file of at most 64 MiB), its
// element nesting checked; ArgumentError naming `source` otherwise.
std::string load_urdf_source(const std::string& source);

// urdfdom's model of `xml`; ArgumentError naming `source` with urdfdom's messages otherwise.
urdf::ModelInterfaceSharedPtr parse_urdf_model(const std::string& xml);

}  // namespace timejerk
