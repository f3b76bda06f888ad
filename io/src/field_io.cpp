#include "auv/io/field_io.hpp"

#include <climits>
#include <cmath>

namespace auv::io {

// ---------------------------------------------------------------- Location

std::string IntegerRule(const Rule& r) {
  // "must be finite and >= 1" -> "must be an integer >= 1", bounds written as integers
  Rule whole = r;
  std::string s = whole.Describe();
  auto integer = [](double x) { return std::to_string(static_cast<long long>(x)); };
  for (const double bound : {r.lo, r.hi}) {
    if (!std::isfinite(bound) || bound != std::floor(bound) || std::abs(bound) > 9e15) continue;
    const std::string shown = FormatNumber(bound);
    const std::size_t at = s.find(shown);
    if (at != std::string::npos) s.replace(at, shown.size(), integer(bound));
  }
  const std::string finite = "must be finite";
  s.replace(0, finite.size(), "must be an integer");
  const std::string and_word = "must be an integer and ";
  if (s.rfind(and_word, 0) == 0) s.replace(0, and_word.size(), "must be an integer ");
  return s;
}

ConfigError Location::Error(const std::string& value, const std::string& rule) const {
  return ConfigError(file, path.empty() ? "/" : path, value, rule);
}

// ---------------------------------------------------------------- ObjectReader

ObjectReader::ObjectReader(JsonView obj, Location where, bool all_required)
    : obj_(obj), where_(std::move(where)), all_required_(all_required) {
  if (!obj_.is_object()) throw where_.Error(obj_.Shown(), "must be a JSON object");
}

ConfigError ObjectReader::Error(const std::string& name, const std::string& value, const std::string& rule) const {
  return (name.empty() ? where_ : where_.At(name)).Error(value, rule);
}

JsonView ObjectReader::Take(const char* name, Presence p) {
  known_.insert(name);
  const JsonView v = obj_.member(name);
  if (!v.exists() && p == Presence::kRequired) throw Error(name, "", "required field is missing");
  return v;
}

std::string ObjectReader::TakeString(const char* name, const std::string& fallback, Presence p) {
  const JsonView v = Take(name, p);
  if (!v.exists()) return fallback;
  if (!v.is_string()) throw Error(name, v.Shown(), "must be a string");
  return v.string();
}

JsonView ObjectReader::Get(const FieldInfo& f) {
  return Take(f.name, all_required_ && f.presence != Presence::kExtension ? Presence::kRequired : f.presence);
}

void ObjectReader::Finish() const {
  for (const auto& [key, value] : obj_.members()) {
    if (known_.count(key)) continue;
    std::string list;
    for (const auto& k : known_) list += (list.empty() ? "" : ", ") + k;
    throw Error(key, value.Shown(), "unknown field (known fields: " + list + ")");
  }
}

double ObjectReader::ReadNumber(const Location& at, JsonView v, const Rule& r) const {
  if (!v.is_number()) throw at.Error(v.Shown(), "must be a number");
  const double d = v.number();
  if (!r.Admits(d) || std::isnan(d)) throw at.Error(v.Shown(), r.Describe());
  return d;
}

void ObjectReader::Number(const FieldInfo& f, double* x, const Rule& r) {
  if (const JsonView v = Get(f); v.exists()) *x = ReadNumber(where_.At(f.name), v, r);
}

void ObjectReader::Integer(const FieldInfo& f, int* x, const Rule& r) {
  const JsonView v = Get(f);
  if (!v.exists()) return;
  if (!v.is_integer()) throw Error(f.name, v.Shown(), "must be an integer");
  const long long i = v.integer();
  if (i < INT_MIN || i > INT_MAX || !r.Admits(static_cast<double>(i))) {
    Rule within = r;  // the rule in words, with the limits of an int where the rule has none
    if (!std::isfinite(within.lo) || within.lo < INT_MIN) within.lo = INT_MIN, within.lo_open = false;
    if (!std::isfinite(within.hi) || within.hi > INT_MAX) within.hi = INT_MAX, within.hi_open = false;
    throw Error(f.name, v.Shown(), IntegerRule(within));
  }
  *x = static_cast<int>(i);
}

void ObjectReader::Vector(const FieldInfo& f, double* x, int n, const Rule& r) {
  const JsonView v = Get(f);
  if (!v.exists()) return;
  if (!v.is_array() || v.size() != static_cast<std::size_t>(n)) {
    throw Error(f.name, v.Shown(), "must be an array of " + std::to_string(n) + " numbers");
  }
  for (int i = 0; i < n; ++i) x[i] = ReadNumber(where_.At(f.name).At(i), v[i], r);
}

void ObjectReader::Numbers(const FieldInfo& f, std::vector<double>* x, const Rule& r, std::size_t min_size) {
  const JsonView v = Get(f);
  if (!v.exists()) return;
  if (!v.is_array() || v.size() < min_size) {
    throw Error(f.name,
                v.Shown(),
                min_size ? "must be an array of at least " + std::to_string(min_size) + " numbers"
                         : std::string("must be an array of numbers"));
  }
  x->clear();
  for (std::size_t i = 0; i < v.size(); ++i) x->push_back(ReadNumber(where_.At(f.name).At(i), v[i], r));
}

void ObjectReader::NumberMap(const FieldInfo& f,
                             std::map<std::string, double>* x,
                             const Rule& r,
                             std::size_t min_size) {
  const JsonView v = Get(f);
  if (!v.exists()) return;
  if (!v.is_object() || v.size() < min_size) {
    throw Error(f.name,
                v.Shown(),
                "must be an object of names to numbers" +
                    (min_size ? " with at least " + std::to_string(min_size) + " entries" : std::string()));
  }
  x->clear();
  for (const auto& [key, value] : v.members()) (*x)[key] = ReadNumber(where_.At(f.name).At(key), value, r);
}

void ObjectReader::String(const FieldInfo& f, std::string* x) {
  const JsonView v = Get(f);
  if (!v.exists()) return;
  if (!v.is_string()) throw Error(f.name, v.Shown(), "must be a string");
  *x = v.string();
}

void ObjectReader::Strings(const FieldInfo& f, std::vector<std::string>* x) {
  const JsonView v = Get(f);
  if (!v.exists()) return;
  if (!v.is_array()) throw Error(f.name, v.Shown(), "must be an array of strings");
  x->clear();
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_string()) throw where_.At(f.name).At(i).Error(v[i].Shown(), "must be a string");
    x->push_back(v[i].string());
  }
}

void ObjectReader::Boolean(const FieldInfo& f, bool* x) {
  const JsonView v = Get(f);
  if (!v.exists()) return;
  if (!v.is_bool()) throw Error(f.name, v.Shown(), "must be true or false");
  *x = v.boolean();
}

void ObjectReader::Enumeration(const FieldInfo& f, int* index, const char* const* names, int n) {
  const JsonView v = Get(f);
  if (!v.exists()) return;
  std::string options;
  for (int i = 0; i < n; ++i) {
    options += (i ? ", " : "") + std::string("\"") + names[i] + "\"";
    if (v.is_string() && v.string() == names[i]) {
      *index = i;
      return;
    }
  }
  throw Error(f.name, v.Shown(), "must be one of " + options);
}

void ObjectReader::Nested(const FieldInfo& f, const char*, const std::function<void(FieldVisitor&)>& visit) {
  const JsonView v = Get(f);
  if (!v.exists()) return;
  ObjectReader inner(v, where_.At(f.name));
  inner.files_ = files_;
  visit(inner);
  inner.Finish();
}

void ObjectReader::NestedOrFile(const FieldInfo& f,
                                const char*,
                                const char* what,
                                const std::function<void(FieldVisitor&)>& visit,
                                bool all_required,
                                const std::function<void()>& validate) {
  const JsonView v = Get(f);
  if (!v.exists()) return;
  const Location at = where_.At(f.name);
  // the object's own rules, located where it was read (its file, or this path)
  const auto check = [&validate](const Location& where) {
    if (!validate) return;
    try {
      validate();
    } catch (const ConfigError& e) {
      throw e.Within(where.file, where.path);
    }
  };
  if (v.is_string() && files_) {
    const FileResolver::File file = files_->Open(v.string(), at);
    ObjectReader inner(file.doc.view(), file.root, all_required);
    inner.files_ = file.files.get();
    visit(inner);
    inner.Finish();
    check(file.root);
    return;
  }
  if (!v.is_object()) {
    throw at.Error(v.Shown(),
                   std::string("must be a ") + what + " object" +
                       (files_ ? std::string(" or the path of a ") + what + " file" : std::string()));
  }
  ObjectReader inner(v, at, all_required);
  inner.files_ = files_;
  visit(inner);
  inner.Finish();
  check(at);
}

void ObjectReader::List(const FieldInfo& f, const char* title, const ListAccess& list) {
  const JsonView v = Get(f);
  if (!v.exists()) return;
  list.resize(0);  // the file's list replaces the default one: elements start from their defaults
  if (v.is_object() && list.single_allowed) {
    list.resize(1);
    ObjectReader inner(v, where_.At(f.name));
    inner.files_ = files_;
    list.visit(0, inner);
    inner.Finish();
    return;
  }
  if (!v.is_array()) {
    throw Error(f.name,
                v.Shown(),
                std::string("must be an array of ") + title + " objects" + (list.single_allowed ? " (or one)" : ""));
  }
  if (list.max_size > 0 && v.size() > list.max_size) {
    throw Error(f.name, std::to_string(v.size()) + " elements", ListSizeRule(title, list.max_size));
  }
  list.resize(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    ObjectReader inner(v[i], where_.At(f.name).At(i));
    inner.files_ = files_;
    list.visit(i, inner);
    inner.Finish();
  }
}

void ObjectReader::Map(const FieldInfo& f, const char* title, const MapAccess& map) {
  const JsonView v = Get(f);
  if (!v.exists()) return;
  if (!v.is_object())
    throw Error(f.name, v.Shown(), std::string("must be an object of names to ") + title + " objects");
  for (const auto& [key, value] : v.members()) {
    ObjectReader inner(value, where_.At(f.name).At(key));
    inner.files_ = files_;
    map.visit(key, inner);
    inner.Finish();
  }
}

// ---------------------------------------------------------------- writer

namespace {

class Writer final : public FieldVisitor {
 public:
  explicit Writer(JsonRef out) : out_(out) {}

 protected:
  void Number(const FieldInfo& f, double* x, const Rule&) override { out_[f.name] = Json(*x); }
  void Integer(const FieldInfo& f, int* x, const Rule&) override { out_[f.name] = Json(*x); }
  void Vector(const FieldInfo& f, double* x, int n, const Rule&) override {
    out_[f.name] = Json(std::vector<double>(x, x + n));
  }
  void Numbers(const FieldInfo& f, std::vector<double>* x, const Rule&, std::size_t) override {
    out_[f.name] = Json(*x);
  }
  void NumberMap(const FieldInfo& f, std::map<std::string, double>* x, const Rule&, std::size_t) override {
    Json m = Json::Object();
    for (const auto& [k, v] : *x) m[k] = Json(v);
    out_[f.name] = m;
  }
  void String(const FieldInfo& f, std::string* x) override { out_[f.name] = Json(*x); }
  void Strings(const FieldInfo& f, std::vector<std::string>* x) override { out_[f.name] = Json(*x); }
  void Boolean(const FieldInfo& f, bool* x) override { out_[f.name] = Json(*x); }
  void Enumeration(const FieldInfo& f, int* index, const char* const* names, int) override {
    out_[f.name] = Json(names[*index]);
  }
  void Nested(const FieldInfo& f, const char*, const std::function<void(FieldVisitor&)>& visit) override {
    Json o = Json::Object();
    Writer w(o.ref());
    visit(w);
    out_[f.name] = o;
  }
  void List(const FieldInfo& f, const char*, const ListAccess& list) override {
    Json a = Json::Array();
    for (std::size_t i = 0; i < list.size(); ++i) {
      Json o = Json::Object();
      Writer w(o.ref());
      list.visit(i, w);
      a.Push(o);
    }
    out_[f.name] = a;
  }
  void Map(const FieldInfo& f, const char*, const MapAccess& map) override {
    Json m = Json::Object();
    for (const std::string& k : map.keys()) {
      Json o = Json::Object();
      Writer w(o.ref());
      map.visit(k, w);
      m[k] = o;
    }
    out_[f.name] = m;
  }

 private:
  JsonRef out_;
};

// ---------------------------------------------------------------- documentation

class DocWriter final : public FieldVisitor {
 public:
  DocWriter(std::string* rows, std::vector<std::pair<std::string, std::string>>* nested)
      : rows_(rows), nested_(nested) {}

 protected:
  void Number(const FieldInfo& f, double* x, const Rule& r) override {
    Row(f, RuleText(r), std::isnan(*x) && r.unset_allowed ? "unset" : FormatNumber(*x));
  }
  void Integer(const FieldInfo& f, int* x, const Rule& r) override {
    Row(f, IntegerRule(r).substr(std::string("must be an ").size()), std::to_string(*x));
  }
  void Vector(const FieldInfo& f, double* x, int n, const Rule& r) override {
    Row(f, std::to_string(n) + " numbers, each " + RuleText(r), List(x, static_cast<std::size_t>(n)));
  }
  void Numbers(const FieldInfo& f, std::vector<double>* x, const Rule& r, std::size_t min_size) override {
    Row(f,
        "array of numbers" + (min_size ? " (at least " + std::to_string(min_size) + ")" : std::string()) + ", each " +
            RuleText(r),
        List(x->data(), x->size()));
  }
  void NumberMap(const FieldInfo& f, std::map<std::string, double>* x, const Rule& r, std::size_t min_size) override {
    std::string d = "{";
    for (const auto& [k, v] : *x) d += (d.size() > 1 ? ", " : "") + ("\"" + k + "\": ") + FormatNumber(v);
    Row(f,
        "object of names to numbers" + (min_size ? " (at least " + std::to_string(min_size) + ")" : std::string()) +
            ", each " + RuleText(r),
        d + "}");
  }
  void String(const FieldInfo& f, std::string* x) override { Row(f, "string", x->empty() ? "-" : "`\"" + *x + "\"`"); }
  void Strings(const FieldInfo& f, std::vector<std::string>* x) override {
    std::string d = "[";
    for (const std::string& s : *x) d += (d.size() > 1 ? ", " : "") + ("\"" + s + "\"");
    Row(f, "array of strings", d + "]");
  }
  void Boolean(const FieldInfo& f, bool* x) override { Row(f, "true or false", *x ? "true" : "false"); }
  void Enumeration(const FieldInfo& f, int* index, const char* const* names, int n) override {
    std::string opts;
    for (int i = 0; i < n; ++i) opts += (i ? " \\| " : "") + std::string("`") + names[i] + "`";
    Row(f, "one of " + opts, std::string("`") + names[*index] + "`");
  }
  void Nested(const FieldInfo& f, const char* title, const std::function<void(FieldVisitor&)>& visit) override {
    Row(f, std::string("object: ") + title, "see below");
    Table(title, visit);
  }
  void NestedOrFile(const FieldInfo& f,
                    const char* title,
                    const char* what,
                    const std::function<void(FieldVisitor&)>& visit,
                    bool all_required,
                    const std::function<void()>&) override {
    Row(f,
        std::string("object: ") + title + (all_required ? " (every field)" : "") + ", or the path of a " + what +
            " file (relative to this file)",
        "see below");
    Table(title, visit);
  }
  void List(const FieldInfo& f, const char* title, const ListAccess& list) override {
    Row(f, std::string("array of ") + title + " objects" + (list.single_allowed ? " (or one object)" : ""), "[]");
    list.resize(1);
    Table(title, [&list](FieldVisitor& v) { list.visit(0, v); });
  }
  void Map(const FieldInfo& f, const char* title, const MapAccess& map) override {
    Row(f, std::string("object of names to ") + title + " objects", "{}");
    Table(title, [&map](FieldVisitor& v) { map.visit("NAME", v); });
  }

 private:
  static std::string RuleText(const Rule& r) {
    std::string s = r.Describe();
    if (r.unset_allowed) s += " (or unset)";
    return s;
  }
  static std::string List(const double* x, std::size_t n) {
    std::string d = "[";
    for (std::size_t i = 0; i < n; ++i) d += (i ? ", " : "") + FormatNumber(x[i]);
    return d + "]";
  }
  void Row(const FieldInfo& f, const std::string& rule, const std::string& def) {
    const bool required = f.presence == Presence::kRequired;
    *rows_ += "| `" + std::string(f.name) + "` | " + f.unit + " | " + (required ? "**required**; " : "") + rule +
              " | " + (required ? "-" : def) + " | " + Cell(f.doc) + " |\n";
  }
  // a table cell: a '|' of the text (a doc listing choices, "a | b") must not end the cell
  static std::string Cell(const std::string& text) {
    std::string out;
    for (const char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
  }
  void Table(const std::string& title, const std::function<void(FieldVisitor&)>& visit) {
    for (const auto& n : *nested_) {
      if (n.first == title) return;  // documented once
    }
    nested_->emplace_back(title, "");
    std::string rows;
    DocWriter inner(&rows, nested_);
    visit(inner);
    for (auto& n : *nested_) {
      if (n.first == title) n.second = rows;
    }
  }

  std::string* rows_;
  std::vector<std::pair<std::string, std::string>>* nested_;
};

constexpr const char* kTableHead = "| field | unit | rule | default | meaning |\n|---|---|---|---|---|\n";

}  // namespace

void WriteFields(const std::function<void(FieldVisitor&)>& visit, JsonRef out) {
  Writer w(out);
  visit(w);
}

std::string FieldDocsOf(const std::string& title,
                        const std::string& intro,
                        const std::function<void(FieldVisitor&)>& visit,
                        std::set<std::string>* documented) {
  std::string rows;
  std::vector<std::pair<std::string, std::string>> nested;
  if (documented) {
    for (const std::string& t : *documented) nested.emplace_back(t, "");  // known: not documented again
  }
  const std::size_t known = nested.size();
  DocWriter d(&rows, &nested);
  visit(d);
  std::string out = "### " + title + "\n\n" + intro + "\n\n" + kTableHead + rows + "\n";
  for (std::size_t i = known; i < nested.size(); ++i) {
    out += "#### " + nested[i].first + "\n\n" + kTableHead + nested[i].second + "\n";
    if (documented) documented->insert(nested[i].first);
  }
  return out;
}

}  // namespace auv::io
