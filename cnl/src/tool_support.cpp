#include "cohort/cnl/tool_support.hpp"

#include "cohort/support/source_loader.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <unistd.h>

namespace cohort::cnl {

bool write_text_file(const std::string& path, const std::string& text, std::string* error) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) {
    *error = std::strerror(errno);
    return false;
  }
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const int saved = errno;
  if (std::fclose(f) != 0 || !written) {
    *error = std::strerror(written ? errno : saved);
    return false;
  }
  return true;
}

std::string make_rule(const std::vector<std::string>& outputs, const std::vector<std::string>& inputs) {
  auto escape = [](const std::string& path) {
    std::string out;
    for (char c : path) {
      if (c == ' ' || c == '#' || c == '\\') out.push_back('\\');
      out.push_back(c);
    }
    return out;
  };
  std::string rule;
  for (const auto& o : outputs) rule += (rule.empty() ? "" : " ") + escape(o);
  rule += ":";
  for (const auto& i : inputs) rule += " " + escape(i);
  return rule + "\n";
}

std::string installed_library_dir(std::string_view folder, std::string_view probe, std::string fallback) {
  char self[4096];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n > 0) {
    const std::string exe(self, static_cast<std::size_t>(n));
    const std::string installed = exe.substr(0, exe.find_last_of('/')) + "/../share/cohort/" + std::string(folder);
    if (support::FileLoader().exists(installed + "/" + std::string(probe))) return installed;
  }
  return fallback;
}

}  // namespace cohort::cnl
