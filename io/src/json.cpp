// The JSON value wrapper and the strict parser: the only translation unit with io/src/ that
// turns text into JSON, and (with the rest of io/src/) the only place that includes nlohmann-json.

#include "auv/io/json.hpp"

#include <cassert>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <type_traits>
#include <utility>
#include <vector>

#include "auv/fields.hpp"

namespace auv::io {
namespace {

using nlohmann::json;

const json& N(const void* p) {
  static const json kNull;  // what an absent view reads as
  return p ? *static_cast<const json*>(p) : kNull;
}
json& M(void* p) {
  assert(p);
  return *static_cast<json*>(p);
}

std::string DumpText(const json& j, int indent) {
  // invalid UTF-8 (a file name, a CSV header) is replaced, never thrown on
  return j.dump(indent, ' ', false, json::error_handler_t::replace);
}

// a compact prefix of `j` of about `budget` characters, serialising no more than that
void ShownInto(const json& j, std::size_t budget, int depth, std::string* out) {
  if (out->size() > budget) return;
  if (depth > 8) {
    *out += "...";
    return;
  }
  switch (j.type()) {
    case json::value_t::object: {
      *out += '{';
      bool first = true;
      for (auto it = j.begin(); it != j.end(); ++it) {
        if (out->size() > budget) break;
        if (!first) *out += ',';
        first = false;
        *out += DumpText(json(it.key().substr(0, budget)), -1) + ':';
        ShownInto(it.value(), budget, depth + 1, out);
      }
      *out += '}';
      return;
    }
    case json::value_t::array: {
      *out += '[';
      for (std::size_t i = 0; i < j.size() && out->size() <= budget; ++i) {
        if (i) *out += ',';
        ShownInto(j[i], budget, depth + 1, out);
      }
      *out += ']';
      return;
    }
    case json::value_t::string: {
      const std::string& s = j.get_ref<const std::string&>();
      *out += DumpText(json(s.size() > budget ? s.substr(0, budget) : s), -1);
      return;
    }
    default:
      *out += DumpText(j, -1);
  }
}

// Builds the DOM from nlohmann's SAX events, keeping the JSON path of the element the parser is on
// (for messages), refusing duplicate keys (nlohmann keeps the last) and nesting deeper than
// kMaxJsonDepth. Each event costs O(1) (a key O(log n) in its object). nlohmann's own DOM builder
// with a parse callback (json_sax_dom_callback_parser, 3.11) scans the whole parent container for
// a discarded value after every object ends, so an array of n objects took O(n^2) (100,000: 2.8 s).
class StrictDom {
 public:
  StrictDom(json* root, const std::string& file) : root_(root), file_(file) {}

  bool null() { return Put(nullptr); }
  bool boolean(bool b) { return Put(b); }
  bool number_integer(json::number_integer_t x) { return Put(x); }
  bool number_unsigned(json::number_unsigned_t x) { return Put(x); }
  bool number_float(json::number_float_t x, const json::string_t&) { return Put(x); }
  bool string(json::string_t& s) { return Put(s); }
  bool binary(json::binary_t& b) { return Put(json::binary(b)); }

  bool start_object(std::size_t) { return Open(json::value_t::object); }
  bool start_array(std::size_t) { return Open(json::value_t::array); }
  bool end_object() { return Close(); }
  bool end_array() { return Close(); }

  bool key(json::string_t& k) {
    Frame& f = frames_.back();
    f.key = k;
    auto& members = f.node->get_ref<json::object_t&>();
    const auto [it, inserted] = members.emplace(k, nullptr);
    if (!inserted) throw ConfigError(file_, Path(), DumpText(json(f.key.substr(0, 60)), -1), "duplicate key");
    f.member = &it->second;
    return true;
  }

  // a syntax error, or a number literal beyond the range of a double (1e999), located here
  template <class Exception>
  bool parse_error(std::size_t, const std::string& token, const Exception& e) {
    if constexpr (std::is_same_v<Exception, json::out_of_range>) {
      if (e.id == 406) {
        Element();  // the number is the element the parser is on
        throw ConfigError(file_, Path(), token.substr(0, 60), "must be finite (the number overflows a double)");
      }
    }
    throw e;
  }

 private:
  struct Frame {
    json* node;
    bool object;
    std::string key;        // object: the key of the member being read
    long index;             // array: the index of the element being read
    json* member{nullptr};  // object: where the value of `key` goes
  };

  void Element() {
    if (!frames_.empty() && !frames_.back().object) ++frames_.back().index;
  }
  std::string Path() const {
    std::string p;
    for (const Frame& f : frames_) p += "/" + (f.object ? f.key : std::to_string(f.index));
    return p;
  }
  // stores a new value: as the root, as the member of the key just read, or as a new array element
  template <class V>
  json* Place(V&& v) {
    if (frames_.empty()) {
      *root_ = json(std::forward<V>(v));
      return root_;
    }
    Frame& f = frames_.back();
    if (f.object) {
      *f.member = json(std::forward<V>(v));
      return f.member;
    }
    auto& elements = f.node->get_ref<json::array_t&>();
    elements.emplace_back(std::forward<V>(v));
    return &elements.back();
  }
  template <class V>
  bool Put(V&& v) {
    Element();
    Place(std::forward<V>(v));
    return true;
  }
  bool Open(json::value_t type) {
    Element();
    if (frames_.size() >= static_cast<std::size_t>(kMaxJsonDepth)) {
      throw ConfigError(file_,
                        Path(),
                        "",
                        "nesting deeper than " + std::to_string(kMaxJsonDepth) +
                            " levels of objects and arrays (the limit of auvtune's reader)");
    }
    // the pointer into the parent stays valid: nothing is added to the parent while this one is open
    json* node = Place(type);
    frames_.push_back(Frame{node, type == json::value_t::object, "", -1});
    return true;
  }
  bool Close() {
    frames_.pop_back();
    return true;
  }

  json* root_;
  const std::string& file_;
  std::vector<Frame> frames_;
};

// a parser message cut to one readable line (it quotes the token it stopped on, which can be long)
std::string Clipped(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return s.size() > 240 ? s.substr(0, 237) + "..." : s;
}

}  // namespace

// ---------------------------------------------------------------- JsonView

bool JsonView::is_null() const { return N(node_).is_null(); }
bool JsonView::is_bool() const { return N(node_).is_boolean(); }
bool JsonView::is_number() const { return N(node_).is_number(); }
bool JsonView::is_integer() const { return N(node_).is_number_integer(); }
bool JsonView::is_string() const { return N(node_).is_string(); }
bool JsonView::is_array() const { return N(node_).is_array(); }
bool JsonView::is_object() const { return N(node_).is_object(); }

bool JsonView::boolean() const {
  assert(is_bool());
  return N(node_).get<bool>();
}
double JsonView::number() const {
  assert(is_number());
  return N(node_).get<double>();
}
long long JsonView::integer() const {
  assert(is_integer());
  const json& j = N(node_);
  if (j.is_number_unsigned()) {
    const auto u = j.get<std::uint64_t>();
    return u > static_cast<std::uint64_t>(std::numeric_limits<long long>::max()) ? std::numeric_limits<long long>::max()
                                                                                 : static_cast<long long>(u);
  }
  return j.get<long long>();
}
std::string JsonView::string() const {
  assert(is_string());
  return N(node_).get<std::string>();
}

std::size_t JsonView::size() const {
  const json& j = N(node_);
  return j.is_array() || j.is_object() ? j.size() : 0;
}

JsonView JsonView::operator[](std::size_t i) const {
  assert(is_array() && i < size());
  return JsonView(&N(node_)[i]);
}

JsonView JsonView::member(std::string_view key) const {
  const json& j = N(node_);
  if (!j.is_object()) return JsonView();
  const auto it = j.find(key);
  return it == j.end() ? JsonView() : JsonView(&*it);
}

std::vector<std::pair<std::string, JsonView>> JsonView::members() const {
  std::vector<std::pair<std::string, JsonView>> out;
  const json& j = N(node_);
  if (!j.is_object()) return out;
  for (auto it = j.begin(); it != j.end(); ++it) out.emplace_back(it.key(), JsonView(&*it));
  return out;
}

std::string JsonView::Dump(int indent) const { return DumpText(N(node_), indent); }

std::string JsonView::Shown() const {
  constexpr std::size_t kShown = 60;
  std::string s;
  ShownInto(N(node_), kShown, 0, &s);
  if (s.size() > kShown) s = s.substr(0, kShown - 3) + "...";
  return s;
}

Json JsonView::Copy() const {
  Json out;
  M(out.node()) = N(node_);
  return out;
}

bool JsonView::operator==(const JsonView& other) const { return N(node_) == N(other.node_); }

// ---------------------------------------------------------------- JsonRef

JsonRef JsonRef::operator[](const std::string& key) { return JsonRef(&M(node_)[key]); }
JsonRef JsonRef::operator[](std::size_t i) {
  assert(M(node_).is_array() && i < M(node_).size());
  return JsonRef(&M(node_)[i]);
}
JsonRef& JsonRef::operator=(const Json& value) {
  M(node_) = N(value.node());
  return *this;
}
void JsonRef::Push(const Json& value) { M(node_).push_back(N(value.node())); }
bool JsonRef::Erase(const std::string& key) { return M(node_).is_object() && M(node_).erase(key) > 0; }

// ---------------------------------------------------------------- Json

void Json::Deleter::operator()(void* p) const { delete static_cast<json*>(p); }

Json::Json() : impl_(new json()) {}
Json::Json(std::nullptr_t) : Json() {}
Json::Json(bool b) : impl_(new json(b)) {}
Json::Json(int x) : impl_(new json(x)) {}
Json::Json(long x) : impl_(new json(x)) {}
Json::Json(long long x) : impl_(new json(x)) {}
Json::Json(unsigned x) : impl_(new json(x)) {}
Json::Json(unsigned long x) : impl_(new json(x)) {}
Json::Json(unsigned long long x) : impl_(new json(x)) {}
Json::Json(double x) : impl_(std::isfinite(x) ? new json(x) : new json(nullptr)) {}
Json::Json(const char* s) : impl_(new json(std::string(s))) {}
Json::Json(const std::string& s) : impl_(new json(s)) {}
Json::Json(std::string_view s) : impl_(new json(std::string(s))) {}
Json::Json(const std::vector<double>& xs) : impl_(new json(json::array())) {
  for (const double x : xs) M(node()).push_back(std::isfinite(x) ? json(x) : json(nullptr));
}
Json::Json(const std::vector<std::string>& xs) : impl_(new json(xs)) {}
Json::Json(const std::vector<int>& xs) : impl_(new json(xs)) {}

Json Json::Object(std::initializer_list<std::pair<std::string, Json>> members) {
  Json out;
  M(out.node()) = json::object();
  for (const auto& [k, v] : members) M(out.node())[k] = N(v.node());
  return out;
}

Json Json::Array(std::initializer_list<Json> elements) {
  Json out;
  M(out.node()) = json::array();
  for (const Json& e : elements) M(out.node()).push_back(N(e.node()));
  return out;
}

Json::Json(const Json& other) : impl_(new json(N(other.node()))) {}
Json::Json(Json&& other) noexcept : impl_(std::move(other.impl_)) { other.impl_.reset(new json()); }
Json& Json::operator=(const Json& other) {
  if (this != &other) M(node()) = N(other.node());
  return *this;
}
Json& Json::operator=(Json&& other) noexcept {
  std::swap(impl_, other.impl_);
  return *this;
}
Json::~Json() = default;

// ---------------------------------------------------------------- the strict parser

Json ParseJson(std::string_view text, const std::string& display_name) {
  Json out;
  try {
    StrictDom dom(&M(out.node()), display_name);
    json::sax_parse(text.begin(), text.end(), &dom);
    return out;
  } catch (const json::parse_error& e) {
    const std::string what = e.what();
    const auto pos = what.find("parse error");
    throw ConfigError(
        display_name, "", "", "malformed JSON: " + Clipped(pos == std::string::npos ? what : what.substr(pos)));
  } catch (const json::exception& e) {
    throw ConfigError(display_name, "", "", "malformed JSON: " + Clipped(e.what()));
  }
}

}  // namespace auv::io
