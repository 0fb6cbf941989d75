#include "seaload/report/report_dir.hpp"

#include <unistd.h>

#include "report/plot_guard.hpp"
#include "seaload/core/errors.hpp"

namespace fs = std::filesystem;

namespace seaload {

ReportDirectory::ReportDirectory(fs::path final_path) : final_(std::move(final_path)) {
  const fs::path parent = final_.parent_path().empty() ? fs::path(".") : final_.parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw InputError("cannot create the report folder '" + parent.string() + "': " + ec.message());
  temporary_ = parent / ("." + final_.filename().string() + ".tmp-" + std::to_string(getpid()));
  fs::remove_all(temporary_, ec);
  fs::create_directory(temporary_, ec);
  if (ec) throw InputError("cannot create '" + temporary_.string() + "': " + ec.message());
  detail::set_folder_to_remove_on_plot_failure(temporary_);
}

ReportDirectory::~ReportDirectory() {
  detail::set_folder_to_remove_on_plot_failure({});
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(temporary_, ec);
  }
}

void ReportDirectory::commit() {
  // Move an older report aside, put the new one in place, then delete the old one.
  const fs::path old = final_.parent_path() / ("." + final_.filename().string() + ".old-" + std::to_string(getpid()));
  std::error_code ec;
  fs::remove_all(old, ec);
  if (fs::exists(final_)) fs::rename(final_, old);
  fs::rename(temporary_, final_);
  fs::remove_all(old, ec);
  committed_ = true;
}

}  // namespace seaload
