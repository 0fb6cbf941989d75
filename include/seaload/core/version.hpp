#pragma once
namespace seaload {
const char* version();     // semantic version of this build
const char* git_commit();  // short commit hash the build came from ("-dirty" if modified)
}  // namespace seaload
