#pragma once
/// @file fields.hpp
/// Field tables: the one description of every configuration and data file of auvtune.
///
/// Every configuration struct (vehicle parameters, gains, run settings, tuning jobs, fit options,
/// checkpoints, tolerances) lists its fields once, in a `void VisitFields(FieldVisitor& v)` member:
/// name, storage, admissible range, unit, a one-line meaning and whether a file must give it. The
/// JSON reader, the JSON writer, `Validate()` and the documentation generator (`auvtune fields`)
/// are FieldVisitors that walk that one table, so a field cannot be read but not checked, checked
/// but not written, or written but not documented.

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace auv {

/// Admissible interval of a numeric field; every bound check also requires a finite value, unless
/// `unset_allowed` (then NaN means "not given": the field falls back to something else, documented).
struct Rule {
  double lo{-std::numeric_limits<double>::infinity()};
  double hi{std::numeric_limits<double>::infinity()};
  bool lo_open{false};        ///< true: value must be > lo; false: >= lo
  bool hi_open{false};        ///< true: value must be < hi; false: <= hi
  bool unset_allowed{false};  ///< NaN is admitted (as "not given"); only in code, never from a file

  bool Admits(double x) const {
    if (unset_allowed && std::isnan(x)) return true;
    if (!std::isfinite(x)) return false;
    if (lo_open ? !(x > lo) : !(x >= lo)) return false;
    if (hi_open ? !(x < hi) : !(x <= hi)) return false;
    return true;
  }
  /// Human-readable rule, e.g. "must be finite and > 0".
  std::string Describe() const;
};

inline Rule AnyFinite() { return Rule{}; }
inline Rule Positive() { return Rule{0.0, std::numeric_limits<double>::infinity(), true, false}; }
inline Rule NonNegative() { return Rule{0.0, std::numeric_limits<double>::infinity(), false, false}; }
inline Rule Closed(double lo, double hi) { return Rule{lo, hi, false, false}; }
inline Rule Open(double lo, double hi) { return Rule{lo, hi, true, true}; }
inline Rule AtLeast(double lo) { return Rule{lo, std::numeric_limits<double>::infinity(), false, false}; }
inline Rule GreaterThan(double lo) { return Rule{lo, std::numeric_limits<double>::infinity(), true, false}; }
/// `r`, or NaN for "not given" (a default taken from elsewhere, e.g. the base scenario).
inline Rule OrUnset(Rule r) {
  r.unset_allowed = true;
  return r;
}

/// Thrown by Validate() and by config loaders when a value breaks its rule.
/// `path` is a JSON-pointer-like path ("/vehicle/m11"), a flag ("--log-every") or a location in a
/// CSV file ("line 3, column 2"); `file` may be empty for errors outside any file.
/// The message reads "FILE: PATH: RULE (got VALUE)".
class ConfigError : public std::invalid_argument {
 public:
  /// `owner` names what the value belongs to when there is no file (e.g. "scenario", "gains").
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

/// Whether a file must give a field. kExtension: optional even in an object whose reader requires
/// every field (a vehicle's terms beyond the paper's model, absent from older files).
enum class Presence { kOptional, kRequired, kExtension };

/// What a visitor is told of a field besides its storage.
struct FieldInfo {
  const char* name;
  const char* unit;
  const char* doc;
  Presence presence;
};

/// Access to a list of structs for a visitor: its size, resizing (readers), and the fields of
/// element i. For documentation, element 0 of a list resized to 1 stands for every element.
struct ListAccess {
  std::function<std::size_t()> size;
  std::function<void(std::size_t)> resize;
  std::function<void(std::size_t, class FieldVisitor&)> visit;
  bool single_allowed{false};  ///< a file may give one object instead of a list of one
  std::size_t max_size{0};     ///< the most elements a list may have (0: no limit), checked before reading any
};

/// The text of the rule a list longer than `max_size` breaks ("must be an array of at most ...").
std::string ListSizeRule(const char* title, std::size_t max_size);

/// Access to a map from names to structs: the keys in order, and the fields of the entry under a
/// key (created when absent).
struct MapAccess {
  std::function<std::vector<std::string>()> keys;
  std::function<void(const std::string&, class FieldVisitor&)> visit;
};

/// Walks the fields of a struct. The public members are what VisitFields calls; a concrete
/// visitor (reader, writer, rule checker, documentation) implements the protected hooks.
class FieldVisitor {
 public:
  virtual ~FieldVisitor() = default;

  void Field(const char* name, double* x, Rule r, const char* unit, const char* doc, Presence p = Presence::kOptional) {
    Number({name, unit, doc, p}, x, r);
  }
  void Field(const char* name, int* x, Rule r, const char* unit, const char* doc, Presence p = Presence::kOptional) {
    Integer({name, unit, doc, p}, x, r);
  }
  /// A count: it passes through a double field (exact below 2^53), for tables that carry run
  /// records (their binary form keeps its 8 bytes).
  void Field(const char* name, long* x, Rule r, const char* unit, const char* doc, Presence p = Presence::kOptional) {
    double d = static_cast<double>(*x);
    Number({name, unit, doc, p}, &d, r);
    *x = static_cast<long>(d);
  }
  template <int N>
  void Field(const char* name,
             Eigen::Matrix<double, N, 1>* x,
             Rule r,
             const char* unit,
             const char* doc,
             Presence p = Presence::kOptional) {
    Vector({name, unit, doc, p}, x->data(), N, r);
  }
  /// A list of numbers of any length (`min_size` at least).
  void Field(const char* name,
             std::vector<double>* x,
             Rule r,
             const char* unit,
             const char* doc,
             Presence p = Presence::kOptional,
             std::size_t min_size = 0) {
    Numbers({name, unit, doc, p}, x, r, min_size);
  }
  /// Names mapped to numbers ({"e_l": 1, "e_b": 1}); `min_size` entries at least.
  void Field(const char* name,
             std::map<std::string, double>* x,
             Rule r,
             const char* unit,
             const char* doc,
             Presence p = Presence::kOptional,
             std::size_t min_size = 0) {
    NumberMap({name, unit, doc, p}, x, r, min_size);
  }
  void Text(const char* name, std::string* x, const char* doc, Presence p = Presence::kOptional) {
    String({name, "-", doc, p}, x);
  }
  void Texts(const char* name, std::vector<std::string>* x, const char* doc, Presence p = Presence::kOptional) {
    Strings({name, "-", doc, p}, x);
  }
  void Flag(const char* name, bool* x, const char* doc, Presence p = Presence::kOptional) {
    Boolean({name, "-", doc, p}, x);
  }
  template <class E, std::size_t N>
  void Choice(const char* name,
              E* x,
              const std::array<const char*, N>& names,
              const char* doc,
              Presence p = Presence::kOptional) {
    int i = static_cast<int>(*x);
    Enumeration({name, "-", doc, p}, &i, names.data(), static_cast<int>(N));
    *x = static_cast<E>(i);
  }
  /// A nested object described by its own VisitFields; `title` names its type in the docs.
  template <class S>
  void Object(const char* name, S* s, const char* title, const char* doc, Presence p = Presence::kOptional) {
    Nested({name, "-", doc, p}, title, [s](FieldVisitor& v) { s->VisitFields(v); });
  }
  /// A nested object given inline or as the path of a file that holds it (relative to the file that
  /// names it, resolved by the reader's io::FileResolver); `what` names it in messages ("vehicle":
  /// "must be a vehicle object or the path of a vehicle file"); `all_required`: every field of the
  /// object must be given (but kExtension ones). Writers and checkers see the object itself.
  template <class S>
  void ObjectOrFile(const char* name,
                    S* s,
                    const char* title,
                    const char* what,
                    const char* doc,
                    Presence p = Presence::kOptional,
                    bool all_required = false) {
    std::function<void()> validate;  // S::Validate(), when S has one: a reader runs it where the object was read
    if constexpr (HasValidate<S>::value) validate = [s] { s->Validate(); };
    NestedOrFile(
        {name, "-", doc, p}, title, what, [s](FieldVisitor& v) { s->VisitFields(v); }, all_required, validate);
  }
  /// A list of nested objects; `max_size` elements at most (0: no limit). A reader refuses a longer
  /// list before it converts any element, so a file with a million of them is refused at once.
  template <class S>
  void Objects(const char* name,
               std::vector<S>* list,
               const char* title,
               const char* doc,
               Presence p = Presence::kOptional,
               bool single_allowed = false,
               std::size_t max_size = 0) {
    ListAccess a;
    a.size = [list] { return list->size(); };
    a.resize = [list](std::size_t n) { list->resize(n); };
    a.visit = [list](std::size_t i, FieldVisitor& v) { (*list)[i].VisitFields(v); };
    a.single_allowed = single_allowed;
    a.max_size = max_size;
    List({name, "-", doc, p}, title, a);
  }
  /// Names mapped to nested objects.
  template <class S>
  void ObjectMap(const char* name,
                 std::map<std::string, S>* map,
                 const char* title,
                 const char* doc,
                 Presence p = Presence::kOptional) {
    MapAccess a;
    a.keys = [map] {
      std::vector<std::string> k;
      for (const auto& e : *map) k.push_back(e.first);
      return k;
    };
    a.visit = [map](const std::string& key, FieldVisitor& v) { (*map)[key].VisitFields(v); };
    Map({name, "-", doc, p}, title, a);
  }

 protected:
  virtual void Number(const FieldInfo& f, double* x, const Rule& r) = 0;
  virtual void Integer(const FieldInfo& f, int* x, const Rule& r) = 0;
  virtual void Vector(const FieldInfo& f, double* x, int n, const Rule& r) = 0;
  virtual void Numbers(const FieldInfo& f, std::vector<double>* x, const Rule& r, std::size_t min_size) = 0;
  virtual void NumberMap(const FieldInfo& f, std::map<std::string, double>* x, const Rule& r, std::size_t min_size) = 0;
  virtual void String(const FieldInfo& f, std::string* x) = 0;
  virtual void Strings(const FieldInfo& f, std::vector<std::string>* x) = 0;
  virtual void Boolean(const FieldInfo& f, bool* x) = 0;
  virtual void Enumeration(const FieldInfo& f, int* index, const char* const* names, int n) = 0;
  virtual void Nested(const FieldInfo& f, const char* title, const std::function<void(FieldVisitor&)>& visit) = 0;
  virtual void List(const FieldInfo& f, const char* title, const ListAccess& list) = 0;
  /// An ObjectOrFile field; by default the object itself, as Nested (readers that resolve file
  /// references, and the documentation, override it).
  virtual void NestedOrFile(const FieldInfo& f,
                            const char* title,
                            const char* what,
                            const std::function<void(FieldVisitor&)>& visit,
                            bool all_required,
                            const std::function<void()>& validate) {
    (void)what;
    (void)all_required;
    (void)validate;
    Nested(f, title, visit);
  }

 private:
  template <class S, class = void>
  struct HasValidate : std::false_type {};
  template <class S>
  struct HasValidate<S, std::void_t<decltype(std::declval<const S&>().Validate())>> : std::true_type {};

 protected:
  virtual void Map(const FieldInfo& f, const char* title, const MapAccess& map) = 0;
};

/// Formats a double for messages and reports: shortest round-trip form, "nan", "inf", "-inf".
std::string FormatNumber(double x);
/// `x` with `decimals` fixed decimals, or `missing` when it is not finite (a value that does not exist).
std::string FormatFixed(double x, int decimals, const char* missing = "-");
/// `x` with `digits` significant digits (%g), or `missing` when it is not finite.
std::string FormatSignificant(double x, int digits = 6, const char* missing = "-");

/// Checks every numeric field of `s` (nested objects and lists included) against its rule; throws
/// ConfigError with the path "/field" relative to the struct and `owner` for context. Used by the
/// Validate() members; cross-field rules are checked by each Validate() itself.
void CheckFieldRulesOf(const std::function<void(FieldVisitor&)>& visit, const std::string& owner);
template <class S>
void CheckFieldRules(S& s, const std::string& owner) {
  CheckFieldRulesOf([&s](FieldVisitor& v) { s.VisitFields(v); }, owner);
}

}  // namespace auv
