#include "core/diag.h"

#include <algorithm>
#include <cstdio>

namespace p3ds {

std::string hexOffset(uint64_t v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%llX", static_cast<unsigned long long>(v));
  return buf;
}

std::string escapeControl(std::string_view text) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto ch = static_cast<unsigned char>(c);
    if (ch < 0x20 || ch == 0x7F) {
      out += "\\x";
      out += kHex[ch >> 4];
      out += kHex[ch & 15];
    } else {
      out += c;
    }
  }
  return out;
}

std::string Diagnostic::str() const {
  std::string out = escapeControl(file);
  if (offset) out += (out.empty() ? "@" : " @") + hexOffset(*offset);
  if (!where.empty()) out += (out.empty() ? "in " : " in ") + escapeControl(where);
  if (!out.empty()) out += ": ";
  if (severity == Severity::Warning) out += "warning: ";
  out += escapeControl(message);
  return out;
}

void Diagnostics::add(Severity s, std::optional<uint64_t> offset, std::string where, std::string message) {
  items_.push_back(Diagnostic{s, file_, offset, std::move(where), std::move(message)});
}

void Diagnostics::setFile(std::string file) {
  file_ = std::move(file);
  for (auto& d : items_) d.file = file_;
}

bool Diagnostics::hasErrors() const { return count(Severity::Error) > 0; }

size_t Diagnostics::count(Severity s) const {
  return static_cast<size_t>(
      std::count_if(items_.begin(), items_.end(), [s](const Diagnostic& d) { return d.severity == s; }));
}

void Diagnostics::append(const Diagnostics& other) {
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

}  // namespace p3ds
