#include "core/diag.h"

#include <algorithm>
#include <cstdio>

namespace p3ds {

std::string hexOffset(uint64_t v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%llX", static_cast<unsigned long long>(v));
  return buf;
}

std::string Diagnostic::str() const {
  std::string out = file;
  if (offset) out += (out.empty() ? "@" : " @") + hexOffset(*offset);
  if (!where.empty()) out += (out.empty() ? "in " : " in ") + where;
  if (!out.empty()) out += ": ";
  if (severity == Severity::Warning) out += "warning: ";
  out += message;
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
  return static_cast<size_t>(std::count_if(items_.begin(), items_.end(), [s](const Diagnostic& d) { return d.severity == s; }));
}

void Diagnostics::append(const Diagnostics& other) {
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

}  // namespace p3ds
