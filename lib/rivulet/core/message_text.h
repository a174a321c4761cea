/// @file message_text.h
/// @brief Text from outside (a library's exception, a damaged file's names) as error messages
/// quote it: one line, and cut with its size said when long, so that a damaged file cannot put
/// megabytes into a message (DESIGN.md "Errors and bad input").
#pragma once

#include <string>

namespace rivulet::core {

/// `text` with newlines and tabs as spaces, and past `max_bytes` cut (at a UTF-8 character) with
/// "… (N bytes)" after it.
inline std::string shortened(std::string text, std::size_t max_bytes = 300) {
  for (char& c : text) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  }
  if (text.size() <= max_bytes) return text;
  std::size_t cut = max_bytes;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
  return text.substr(0, cut) + "… (" + std::to_string(text.size()) + " bytes)";
}

}  // namespace rivulet::core
