#pragma once
/// @file field_io.hpp
/// Field tables (fields.hpp) read from JSON, written to JSON and documented in Markdown.
///
/// The reader is strict: a wrong type, a missing required field, an unknown field or a number
/// outside its rule throws ConfigError naming the file, the JSON path, the value and the rule.

#include <functional>
#include <memory>
#include <set>
#include <string>
#include <type_traits>

#include "auv/fields.hpp"
#include "auv/io/json.hpp"

namespace auv::io {

/// An integer rule in words: "must be an integer >= 1", "must be an integer in [1, 1000]".
std::string IntegerRule(const Rule& r);

/// Where a JSON value sits: the file it came from and its JSON path ("" is the document itself).
struct Location {
  std::string file;
  std::string path;

  Location At(const std::string& key) const { return {file, path + "/" + key}; }
  Location At(std::size_t index) const { return {file, path + "/" + std::to_string(index)}; }
  /// ConfigError(file, path, value, rule); the path of the document itself reads "/".
  ConfigError Error(const std::string& value, const std::string& rule) const;
};

/// Opens the files that ObjectOrFile fields name: relative to the file being read, on disk or in
/// the embedded configs (core's config reader implements it).
class FileResolver {
 public:
  virtual ~FileResolver() = default;
  struct File {
    Json doc;                                   // the file's document
    Location root;                              // where it is read from (for messages)
    std::shared_ptr<const FileResolver> files;  // the resolver of the references inside it
  };
  /// The file `ref` names at `at`; throws ConfigError located at `at` when it cannot be read.
  virtual File Open(const std::string& ref, const Location& at) const = 0;
};

/// Reads one JSON object through a field table (the struct's VisitFields), or field by field
/// (Take, TakeString) where a field needs more than a table can say. Every member of the object
/// must be read: Finish() throws on the first unknown one, naming the known fields.
class ObjectReader final : public FieldVisitor {
 public:
  /// Throws unless `obj` is an object. `all_required`: every visited field must be present.
  ObjectReader(JsonView obj, Location where, bool all_required = false);

  /// Marks `name` known and returns its value, or an absent view (throws when required and absent).
  JsonView Take(const char* name, Presence p = Presence::kOptional);
  /// A string member, or `fallback` when absent.
  std::string TakeString(const char* name, const std::string& fallback, Presence p = Presence::kOptional);
  /// An error located at the member `name` ("" = the object itself).
  ConfigError Error(const std::string& name, const std::string& value, const std::string& rule) const;
  const Location& where() const { return where_; }
  JsonView object() const { return obj_; }
  /// Throws on the first member that was not read.
  void Finish() const;
  /// Resolves the file references of ObjectOrFile fields (here and in nested objects); without
  /// one, such a field must be given inline.
  void SetFiles(const FileResolver* files) { files_ = files; }

 protected:
  void Number(const FieldInfo& f, double* x, const Rule& r) override;
  void Integer(const FieldInfo& f, int* x, const Rule& r) override;
  void Vector(const FieldInfo& f, double* x, int n, const Rule& r) override;
  void Numbers(const FieldInfo& f, std::vector<double>* x, const Rule& r, std::size_t min_size) override;
  void NumberMap(const FieldInfo& f, std::map<std::string, double>* x, const Rule& r, std::size_t min_size) override;
  void String(const FieldInfo& f, std::string* x) override;
  void Strings(const FieldInfo& f, std::vector<std::string>* x) override;
  void Boolean(const FieldInfo& f, bool* x) override;
  void Enumeration(const FieldInfo& f, int* index, const char* const* names, int n) override;
  void Nested(const FieldInfo& f, const char* title, const std::function<void(FieldVisitor&)>& visit) override;
  void List(const FieldInfo& f, const char* title, const ListAccess& list) override;
  void Map(const FieldInfo& f, const char* title, const MapAccess& map) override;
  void NestedOrFile(const FieldInfo& f,
                    const char* title,
                    const char* what,
                    const std::function<void(FieldVisitor&)>& visit,
                    bool all_required,
                    const std::function<void()>& validate) override;

 private:
  JsonView Get(const FieldInfo& f);
  double ReadNumber(const Location& at, JsonView v, const Rule& r) const;

  JsonView obj_;
  Location where_;
  bool all_required_;
  const FileResolver* files_{nullptr};
  std::set<std::string> known_;
};

namespace internal {
template <class S, class = void>
struct HasValidate : std::false_type {};
template <class S>
struct HasValidate<S, std::void_t<decltype(std::declval<const S&>().Validate())>> : std::true_type {};
}  // namespace internal

/// Reads the fields of `*s` from `obj` strictly, then runs s->Validate() (when S has one) and
/// locates its errors at `where`.
template <class S>
void ReadStruct(JsonView obj, const Location& where, S* s, bool all_required = false) {
  ObjectReader r(obj, where, all_required);
  s->VisitFields(r);
  r.Finish();
  if constexpr (internal::HasValidate<S>::value) {
    try {
      s->Validate();
    } catch (const ConfigError& e) {
      throw e.Within(where.file, where.path);
    }
  }
}

/// Writes every field of a table into the object `out` (NaN as null).
void WriteFields(const std::function<void(FieldVisitor&)>& visit, JsonRef out);
/// The JSON object of a struct's field table.
template <class S>
Json ToJson(S s) {
  Json j = Json::Object();
  WriteFields([&s](FieldVisitor& v) { s.VisitFields(v); }, j.ref());
  return j;
}

/// Markdown documentation of a field table: "### TITLE", `intro`, one row per field (unit, rule,
/// default, meaning), then the tables of the nested object types it uses.
/// `documented`: the titles of nested tables documented before (in the same page), not repeated;
/// this call's nested titles are added to it.
std::string FieldDocsOf(const std::string& title,
                        const std::string& intro,
                        const std::function<void(FieldVisitor&)>& visit,
                        std::set<std::string>* documented = nullptr);
template <class S>
std::string FieldDocs(const std::string& title,
                      const std::string& intro,
                      S s,
                      std::set<std::string>* documented = nullptr) {
  return FieldDocsOf(
      title, intro, [&s](FieldVisitor& v) { s.VisitFields(v); }, documented);
}

}  // namespace auv::io
