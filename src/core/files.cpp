#include "seaload/core/files.hpp"

#include <openssl/evp.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <random>
#include <sstream>

#include "seaload/core/errors.hpp"

namespace fs = std::filesystem;

namespace seaload {

static fs::path temporary_sibling(const fs::path& path) {
  std::random_device rd;
  return path.parent_path() /
         ("." + path.filename().string() + ".tmp-" + std::to_string(getpid()) + "-" + std::to_string(rd() % 100000));
}

void write_file_atomically(const fs::path& path, const std::function<void(std::ostream&)>& write, bool binary) {
  if (!path.parent_path().empty() && !fs::is_directory(path.parent_path()))
    throw InputError("cannot write '" + path.string() + "': folder '" + path.parent_path().string() +
                     "' does not exist");
  const fs::path tmp = temporary_sibling(path);
  try {
    {
      std::ofstream out(tmp, binary ? std::ios::binary : std::ios::out);
      if (!out) throw InputError("cannot write '" + path.string() + "'");
      write(out);
      out.flush();
      if (!out) throw Error("write to '" + path.string() + "' failed");
    }
    fs::rename(tmp, path);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

std::string read_file(const fs::path& path, bool binary) {
  std::ifstream in(path, binary ? std::ios::binary : std::ios::in);
  if (!in) throw InputError("cannot open '" + path.string() + "'" + (fs::exists(path) ? "" : ": no such file"));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string sha256_of_bytes(const std::string& bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(), nullptr);
  static const char* hex = "0123456789abcdef";
  std::string s;
  for (unsigned int i = 0; i < length; ++i) {
    s += hex[digest[i] >> 4];
    s += hex[digest[i] & 15];
  }
  return s;
}

std::string sha256_of_file(const fs::path& path) { return sha256_of_bytes(read_file(path, true)); }

std::string lowercase_extension(const fs::path& path) {
  std::string ext = path.extension().string();
  if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace seaload
