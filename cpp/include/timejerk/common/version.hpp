#pragma once

namespace timejerk {

/// The package version; CMake defines it from pyproject.toml (the only place it is written).
inline constexpr const char* version = TIMEJERK_VERSION;

}  // namespace timejerk
