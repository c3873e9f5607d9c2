#include "cohort/support/path.hpp"

namespace cohort::support {

std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

std::string join_path(const std::string& folder, const std::string& file) {
  if (folder.empty() || (!file.empty() && file[0] == '/')) return file;
  return folder.back() == '/' ? folder + file : folder + "/" + file;
}

}  // namespace cohort::support
