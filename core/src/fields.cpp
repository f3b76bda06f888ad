#include "auv/fields.hpp"

#include <charconv>
#include <cmath>

namespace auv {

std::string FormatNumber(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), x);
  return std::string(buf, res.ptr);
}

std::string Rule::Describe() const {
  std::string s = "must be finite";
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi) {
    s += std::string(" and in ") + (lo_open ? "(" : "[") + FormatNumber(lo) + ", " + FormatNumber(hi) +
         (hi_open ? ")" : "]");
  } else if (has_lo) {
    s += std::string(" and ") + (lo_open ? "> " : ">= ") + FormatNumber(lo);
  } else if (has_hi) {
    s += std::string(" and ") + (hi_open ? "< " : "<= ") + FormatNumber(hi);
  }
  return s;
}

namespace {
std::string Compose(const std::string& file, const std::string& path, const std::string& value,
                    const std::string& rule, const std::string& owner) {
  std::string where = file.empty() ? owner : file;
  std::string msg = where.empty() ? "" : where + ": ";
  msg += (path.empty() ? "" : path + ": ") + rule;  // file-level errors have no JSON path
  if (!value.empty()) msg += " (got " + value + ")";
  return msg;
}
}  // namespace

ConfigError::ConfigError(std::string file, std::string path, std::string value, std::string rule, std::string owner)
    : std::invalid_argument(Compose(file, path, value, rule, owner)),
      file_(std::move(file)),
      path_(std::move(path)),
      value_(std::move(value)),
      rule_(std::move(rule)),
      owner_(std::move(owner)) {}

ConfigError ConfigError::Within(const std::string& file, const std::string& prefix) const {
  return ConfigError(file.empty() ? file_ : file, prefix + path_, value_, rule_, owner_);
}

}  // namespace auv
