#pragma once
/// @file fields.hpp
/// Field tables for configuration aggregates.
///
/// Every configuration struct (vehicle parameters, gains, run settings) lists its fields once, in a
/// `template <class V> void VisitFields(V& v)` member: name, storage, admissible range, unit and a
/// one-line meaning. The JSON reader, the JSON writer, `Validate()` and the documentation generator
/// all walk that one table, so a field cannot be read but not checked, or checked but not written.

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace auv {

/// Admissible interval of a numeric field; every bound check also requires a finite value.
struct Rule {
  double lo{-std::numeric_limits<double>::infinity()};
  double hi{std::numeric_limits<double>::infinity()};
  bool lo_open{false};  ///< true: value must be > lo; false: >= lo
  bool hi_open{false};  ///< true: value must be < hi; false: <= hi

  bool Admits(double x) const {
    if (!std::isfinite(x)) return false;
    if (lo_open ? !(x > lo) : !(x >= lo)) return false;
    if (hi_open ? !(x < hi) : !(x <= hi)) return false;
    return true;
  }
  /// Human-readable rule, e.g. "finite and > 0".
  std::string Describe() const;
};

inline Rule AnyFinite() { return Rule{}; }
inline Rule Positive() { return Rule{0.0, std::numeric_limits<double>::infinity(), true, false}; }
inline Rule NonNegative() { return Rule{0.0, std::numeric_limits<double>::infinity(), false, false}; }
inline Rule Closed(double lo, double hi) { return Rule{lo, hi, false, false}; }
inline Rule Open(double lo, double hi) { return Rule{lo, hi, true, true}; }
inline Rule AtLeast(double lo) { return Rule{lo, std::numeric_limits<double>::infinity(), false, false}; }
inline Rule GreaterThan(double lo) {
  return Rule{lo, std::numeric_limits<double>::infinity(), true, false};
}

/// Thrown by Validate() and by config loaders when a value breaks its rule.
/// `path` is a JSON pointer-like path ("/vehicle/m11"); `file` may be empty for in-code configs.
class ConfigError : public std::invalid_argument {
 public:
  /// `owner` names the struct for errors raised outside any file (e.g. "SimConfig").
  ConfigError(std::string file, std::string path, std::string value, std::string rule, std::string owner = "");
  /// The same error located in `file` under the JSON path `prefix` (prefix + path()).
  ConfigError Within(const std::string& file, const std::string& prefix) const;
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const std::string& value() const { return value_; }
  const std::string& rule() const { return rule_; }

 private:
  std::string file_, path_, value_, rule_, owner_;
};

/// Formats a double for messages and reports (shortest round-trip form, "nan", "inf").
std::string FormatNumber(double x);

/// Checks every numeric field of `s` against its rule; throws ConfigError with the path "/field"
/// relative to the struct and `owner` (the struct's name) for context.
/// Used by the Validate() members; cross-field rules are checked by each Validate() itself.
template <class S>
void CheckFieldRules(S& s, const std::string& owner);

namespace internal {

class RuleChecker {
 public:
  explicit RuleChecker(std::string owner) : owner_(std::move(owner)) {}
  void Field(const char* name, double* x, Rule r, const char*, const char*) { Check(name, *x, r); }
  void Field(const char* name, int* x, Rule r, const char*, const char*) {
    Check(name, static_cast<double>(*x), r);
  }
  template <int N>
  void Field(const char* name, Eigen::Matrix<double, N, 1>* x, Rule r, const char*, const char*) {
    for (int i = 0; i < N; ++i) Check(std::string(name) + "/" + std::to_string(i), (*x)[i], r);
  }
  void Flag(const char*, bool*, const char*) {}
  template <class E, std::size_t N>
  void Choice(const char*, E*, const std::array<const char*, N>&, const char*) {}

 private:
  void Check(const std::string& name, double x, const Rule& r) {
    if (!r.Admits(x)) throw ConfigError("", "/" + name, FormatNumber(x), r.Describe(), owner_);
  }
  std::string owner_;
};

}  // namespace internal

template <class S>
void CheckFieldRules(S& s, const std::string& owner) {
  internal::RuleChecker checker(owner);
  s.VisitFields(checker);
}

}  // namespace auv
