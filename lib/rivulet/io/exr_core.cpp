// OpenEXR Core C API plumbing shared by every header reader: magic number, context lifetime, the
// error handler, printable header text.
#include "rivulet/io/exr_core.h"

#include <fstream>

#include <fmt/format.h>

namespace rivulet::io {

namespace {

thread_local std::string g_last_core_error;

void remember_core_error(exr_const_context_t, exr_result_t code, const char* message) {
  g_last_core_error =
      fmt::format("{} ({})", message ? message : exr_get_default_error_message(code),
                  exr_get_error_code_as_string(code));
}

// Length of the valid UTF-8 sequence starting at s[i] (0 if invalid).
std::size_t utf8_length(const std::string& s, std::size_t i) {
  const auto c = static_cast<unsigned char>(s[i]);
  const std::size_t n = c >= 0xf0 && c <= 0xf4 ? 4 : c >= 0xe0 ? 3 : c >= 0xc2 && c < 0xe0 ? 2 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((static_cast<unsigned char>(s[i + k]) & 0xc0) != 0x80) return 0;
  }
  return n;
}

}  // namespace

bool is_exr_magic(const unsigned char* bytes, std::size_t size) {
  return size >= 4 && bytes[0] == 0x76 && bytes[1] == 0x2f && bytes[2] == 0x31 && bytes[3] == 0x01;
}

bool is_exr_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char magic[4] = {0, 0, 0, 0};
  in.read(reinterpret_cast<char*>(magic), 4);
  return is_exr_magic(magic, static_cast<std::size_t>(in.gcount()));
}

std::string printable(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += text[i++];
      continue;
    }
    const std::size_t n = c >= 0x80 ? utf8_length(text, i) : 0;
    if (n > 0) {
      out.append(text, i, n);
      i += n;
    } else {
      out += fmt::format("\\x{:02x}", c);
      ++i;
    }
  }
  return out;
}

ExrCoreFile::ExrCoreFile(const std::string& path, exr_context_initializer_t init) {
  g_last_core_error.clear();
  init.error_handler_fn = &remember_core_error;
  result_ = exr_start_read(&context_, path.c_str(), &init);
  if (result_ != EXR_ERR_SUCCESS) context_ = nullptr;  // the Core released what it allocated
}

ExrCoreFile::~ExrCoreFile() {
  if (context_) exr_finish(&context_);
}

std::string ExrCoreFile::error(exr_result_t result) {
  return printable(g_last_core_error.empty() ? std::string(exr_get_default_error_message(result))
                                             : g_last_core_error);
}

}  // namespace rivulet::io
