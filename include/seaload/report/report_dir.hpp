// A report folder built atomically: files go into a temporary sibling folder, which replaces
// the final folder only when commit() is called; destroyed uncommitted, it is removed.
#pragma once
#include <filesystem>
#include <string>

namespace seaload {

class ReportDirectory {
 public:
  explicit ReportDirectory(std::filesystem::path final_path);
  ~ReportDirectory();
  ReportDirectory(const ReportDirectory&) = delete;
  ReportDirectory& operator=(const ReportDirectory&) = delete;

  // Where a file of the report is written before commit().
  std::filesystem::path file(const std::string& name) const { return temporary_ / name; }
  const std::filesystem::path& final_path() const { return final_; }
  void commit();

 private:
  std::filesystem::path final_, temporary_;
  bool committed_ = false;
};

}  // namespace seaload
