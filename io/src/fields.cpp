#include "auv/fields.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace auv {

std::string FormatNumber(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), x);
  return std::string(buf, res.ptr);
}

std::string FormatFixed(double x, int decimals, const char* missing) {
  if (!std::isfinite(x)) return missing;
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, x);
  return buf;
}

std::string FormatSignificant(double x, int digits, const char* missing) {
  if (!std::isfinite(x)) return missing;
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*g", digits, x);
  return buf;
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

std::string ListSizeRule(const char* title, std::size_t max_size) {
  return "must be an array of at most " + std::to_string(max_size) + " " + title + " objects";
}

namespace {

std::string Compose(const std::string& file,
                    const std::string& path,
                    const std::string& value,
                    const std::string& rule,
                    const std::string& owner) {
  const std::string where = file.empty() ? owner : file;
  std::string msg = where.empty() ? "" : where + ": ";
  msg += (path.empty() ? "" : path + ": ") + rule;  // file-level errors have no JSON path
  if (!value.empty()) msg += " (got " + value + ")";
  return msg;
}

// the rule check of CheckFieldRules: numbers against their rules, recursively
class RuleChecker final : public FieldVisitor {
 public:
  RuleChecker(std::string owner, std::string prefix) : owner_(std::move(owner)), prefix_(std::move(prefix)) {}

 protected:
  void Number(const FieldInfo& f, double* x, const Rule& r) override { Check(f.name, *x, r); }
  void Integer(const FieldInfo& f, int* x, const Rule& r) override { Check(f.name, static_cast<double>(*x), r); }
  void Vector(const FieldInfo& f, double* x, int n, const Rule& r) override {
    for (int i = 0; i < n; ++i) Check(std::string(f.name) + "/" + std::to_string(i), x[i], r);
  }
  void Numbers(const FieldInfo& f, std::vector<double>* x, const Rule& r, std::size_t) override {
    for (std::size_t i = 0; i < x->size(); ++i) Check(std::string(f.name) + "/" + std::to_string(i), (*x)[i], r);
  }
  void NumberMap(const FieldInfo& f, std::map<std::string, double>* x, const Rule& r, std::size_t) override {
    for (const auto& [k, v] : *x) Check(std::string(f.name) + "/" + k, v, r);
  }
  void String(const FieldInfo&, std::string*) override {}
  void Strings(const FieldInfo&, std::vector<std::string>*) override {}
  void Boolean(const FieldInfo&, bool*) override {}
  void Enumeration(const FieldInfo&, int*, const char* const*, int) override {}
  void Nested(const FieldInfo& f, const char*, const std::function<void(FieldVisitor&)>& visit) override {
    RuleChecker inner(owner_, prefix_ + "/" + f.name);
    visit(inner);
  }
  void List(const FieldInfo& f, const char* title, const ListAccess& list) override {
    if (list.max_size > 0 && list.size() > list.max_size) {
      throw ConfigError("",
                        prefix_ + "/" + f.name,
                        std::to_string(list.size()) + " elements",
                        ListSizeRule(title, list.max_size),
                        owner_);
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
      RuleChecker inner(owner_, prefix_ + "/" + f.name + "/" + std::to_string(i));
      list.visit(i, inner);
    }
  }
  void Map(const FieldInfo& f, const char*, const MapAccess& map) override {
    for (const std::string& k : map.keys()) {
      RuleChecker inner(owner_, prefix_ + "/" + f.name + "/" + k);
      map.visit(k, inner);
    }
  }

 private:
  void Check(const std::string& name, double x, const Rule& r) const {
    if (!r.Admits(x)) throw ConfigError("", prefix_ + "/" + name, FormatNumber(x), r.Describe(), owner_);
  }
  std::string owner_, prefix_;
};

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

void CheckFieldRulesOf(const std::function<void(FieldVisitor&)>& visit, const std::string& owner) {
  RuleChecker checker(owner, "");
  visit(checker);
}

}  // namespace auv
