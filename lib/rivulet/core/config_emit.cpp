// The canonical YAML text of a config tree (the resolved config's to_yaml(), which its hash is
// taken of): keys sorted, maps in block style, lists of maps as block lists, other lists in flow
// style, and scalars written plain unless YAML needs quotes. The layout and the quoting rules are
// those of yaml-cpp 0.7's emitter, which wrote this text before, so hashes of earlier configs
// hold (tests/core/config_emit_test.cpp pins them).
#include <algorithm>
#include <deque>

#include <fmt/format.h>

#include "rivulet/core/config_tree.h"

namespace rivulet::core::config_detail {

namespace {

bool is_null_text(const std::string& s) {
  return s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL";
}

bool blank_or_break(char c) {
  return c == ' ' || c == '\t' || c == '\n';
}

// The C0/C1 controls, DEL and the byte-order mark, which a plain scalar may not hold.
std::size_t unprintable_at(const std::string& s, std::size_t i) {
  const auto c = static_cast<unsigned char>(s[i]);
  if (c <= 0x08 || c == 0x0B || c == 0x0C || (c >= 0x0E && c <= 0x1F) || c == 0x7F) return 1;
  const auto next = i + 1 < s.size() ? static_cast<unsigned char>(s[i + 1]) : 0;
  if (c == 0xC2 && next >= 0x80 && next <= 0x9F && next != 0x85) return 2;
  if (c == 0xEF && next == 0xBB && i + 2 < s.size() &&
      static_cast<unsigned char>(s[i + 2]) == 0xBF) {
    return 3;
  }
  return 0;
}

// Whether `s` may be written without quotes (in a flow list when `flow`).
bool plain_ok(const std::string& s, bool flow) {
  if (is_null_text(s)) return false;
  const char first = s[0];
  const char second = s.size() > 1 ? s[1] : '\0';
  if (blank_or_break(first) ||
      std::string_view(",[]{}#&*!|>'\"%@`").find(first) != std::string_view::npos) {
    return false;
  }
  if ((first == '-' || first == '?' || first == ':') &&
      (second == '\0' || blank_or_break(second))) {
    return false;
  }
  if (s.back() == ' ') return false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    const char next = i + 1 < s.size() ? s[i + 1] : '\0';
    if (c == '\n' || c == '\t' || unprintable_at(s, i)) return false;
    if (c == ':' && (next == '\0' || blank_or_break(next))) return false;
    if (blank_or_break(c) && next == '#') return false;
    if (flow) {
      if (std::string_view(",?[]{}").find(c) != std::string_view::npos) return false;
      if (c == ':' && std::string_view(",[]{}").find(next) != std::string_view::npos) return false;
    }
  }
  return true;
}

// One UTF-8 code point from s[i] (advancing i); a stray byte stands for itself.
unsigned code_point(const std::string& s, std::size_t& i) {
  const auto c = static_cast<unsigned char>(s[i++]);
  const int extra = c >= 0xF0 ? 3 : c >= 0xE0 ? 2 : c >= 0xC0 ? 1 : 0;
  if (extra == 0 || i + extra > s.size()) return c;
  unsigned cp = c & (0x3F >> extra);
  for (int k = 0; k < extra; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i++]) & 0x3F);
  return cp;
}

void write_quoted(std::string& out, const std::string& s) {
  out += '"';
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t start = i;
    const unsigned cp = code_point(s, i);
    switch (cp) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\b':
        out += "\\b";
        break;
      default:
        if (cp < 0x20 || (cp >= 0x80 && cp <= 0xA0)) {
          out += fmt::format("\\x{:02x}", cp);
        } else if (cp == 0xFEFF) {
          out += "\\ufeff";
        } else {
          out.append(s, start, i - start);
        }
    }
  }
  out += '"';
}

void write_scalar(std::string& out, const std::string& s, bool flow) {
  if (plain_ok(s, flow)) {
    out += s;
  } else {
    write_quoted(out, s);
  }
}

bool has_map(const ConfigNode& node) {
  if (node.is_map()) return true;
  return std::any_of(node.items().begin(), node.items().end(), has_map);
}

bool is_block(const ConfigNode& node) {
  return (node.is_map() && node.size() > 0) || (node.is_sequence() && has_map(node));
}

void write_flow(std::string& out, const ConfigNode& node) {
  if (node.is_sequence()) {
    out += '[';
    for (std::size_t i = 0; i < node.items().size(); ++i) {
      if (i > 0) out += ", ";
      write_flow(out, node.items()[i]);
    }
    out += ']';
  } else if (node.is_map()) {
    out += "{}";  // a flow map is only ever empty here: lists holding maps are block lists
  } else if (node.is_scalar()) {
    write_scalar(out, node.text(), true);
  } else {
    out += '~';
  }
}

// Sorted views of the maps being written, one buffer per depth (no allocation per list item).
using SortBuffers = std::deque<std::vector<const ConfigNode::Entry*>>;  // references stay valid

void write_block(std::string& out, const ConfigNode& node, int indent, bool inline_first,
                 SortBuffers& buffers);

// A value after "key:" or "-": on the same line when it is flow, else on the next lines.
void write_value(std::string& out, const ConfigNode& value, int indent, bool after_dash,
                 SortBuffers& buffers) {
  if (value.is_map() && value.size() == 0 && !after_dash) {
    out += '\n';
    out.append(static_cast<std::size_t>(indent), ' ');
    out += "{}\n";
  } else if (!is_block(value)) {
    out += ' ';
    if (value.is_scalar()) {
      write_scalar(out, value.text(), false);
    } else {
      write_flow(out, value);
    }
    out += '\n';
  } else if (after_dash && value.is_map()) {
    out += ' ';
    write_block(out, value, indent, true, buffers);
  } else {
    out += '\n';
    write_block(out, value, indent, false, buffers);
  }
}

// A block map or block list at `indent`; `inline_first`: its first line follows a "- ".
void write_block(std::string& out, const ConfigNode& node, int indent, bool inline_first,
                 SortBuffers& buffers) {
  const auto pad = static_cast<std::size_t>(indent);
  if (node.is_map()) {
    const auto depth = static_cast<std::size_t>(indent / 2);
    if (buffers.size() <= depth) buffers.resize(depth + 1);
    std::vector<const ConfigNode::Entry*>& sorted = buffers[depth];
    sorted.clear();
    for (const auto& entry : node.entries()) sorted.push_back(&entry);
    std::sort(sorted.begin(), sorted.end(),
              [](const auto* a, const auto* b) { return a->key < b->key; });
    for (std::size_t i = 0; i < sorted.size(); ++i) {
      if (i > 0 || !inline_first) out.append(pad, ' ');
      write_scalar(out, sorted[i]->key, false);
      out += ':';
      write_value(out, sorted[i]->value, indent + 2, false, buffers);
    }
  } else {
    for (std::size_t i = 0; i < node.items().size(); ++i) {
      if (i > 0 || !inline_first) out.append(pad, ' ');
      out += '-';
      write_value(out, node.items()[i], indent + 2, true, buffers);
    }
  }
}

}  // namespace

std::string emit_yaml(const ConfigNode& root) {
  std::string out;
  SortBuffers buffers;
  if (is_block(root)) {
    write_block(out, root, 0, false, buffers);
  } else if (root.is_scalar()) {
    write_scalar(out, root.text(), false);
    out += '\n';
  } else {
    write_flow(out, root);
    out += '\n';
  }
  return out;
}

}  // namespace rivulet::core::config_detail
