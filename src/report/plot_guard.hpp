// PLplot ends the process (exit()) on an internal error; its exit handler removes the report's
// temporary folder first so nothing half-written is left behind.
#pragma once
#include <filesystem>

namespace seaload::detail {
void set_folder_to_remove_on_plot_failure(const std::filesystem::path& folder);
}
