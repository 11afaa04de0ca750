#include "text_output.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "math/error.h"

namespace cli {

TextOutput::~TextOutput() {
  if (f_) std::fclose(f_);  // errors were reported by close() on the normal path
}

void TextOutput::fail(const char* what) const {
  throw fpk::IoError("output '" + path_ + "': cannot " + what + ": " + std::strerror(errno));
}

void TextOutput::open_fresh(const std::string& path) {
  path_ = path;
  f_ = std::fopen(path.c_str(), "wb");
  if (!f_) fail("create");
}

void TextOutput::open_truncated(const std::string& path, uint64_t keep_bytes) {
  path_ = path;
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) {
    // Cutting in place keeps the prefix as it is on disk: a crash here leaves the
    // old, longer file, which the next resume cuts again.
    std::filesystem::resize_file(path, keep_bytes, ec);
    if (ec) throw fpk::IoError("output '" + path + "': cannot truncate to " + std::to_string(keep_bytes) + " bytes: " + ec.message());
  }
  f_ = std::fopen(path.c_str(), "ab");
  if (!f_) fail("open for appending");
}

void TextOutput::write(const std::string& text) {
  if (std::fwrite(text.data(), 1, text.size(), f_) != text.size()) fail("write");
}

void TextOutput::flush() {
  if (f_ && std::fflush(f_) != 0) fail("flush");
}

void TextOutput::close() {
  if (!f_) return;
  std::FILE* f = f_;
  f_ = nullptr;
  if (std::fclose(f) != 0) fail("close");
}

}  // namespace cli
