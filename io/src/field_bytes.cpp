#include "auv/io/field_bytes.hpp"

#include <cstdint>
#include <cstring>

namespace auv::io {
namespace {

class ByteWriter final : public FieldVisitor {
 public:
  explicit ByteWriter(std::string* out) : out_(out) {}

 protected:
  void Number(const FieldInfo&, double* x, const Rule&) override { Put(*x); }
  void Integer(const FieldInfo&, int* x, const Rule&) override { Put(static_cast<std::int32_t>(*x)); }
  void Vector(const FieldInfo&, double* x, int n, const Rule&) override {
    out_->append(reinterpret_cast<const char*>(x), static_cast<std::size_t>(n) * sizeof(double));
  }
  void Numbers(const FieldInfo&, std::vector<double>* x, const Rule&, std::size_t) override {
    Put<std::uint64_t>(x->size());
    if (!x->empty()) out_->append(reinterpret_cast<const char*>(x->data()), x->size() * sizeof(double));
  }
  void NumberMap(const FieldInfo&, std::map<std::string, double>* x, const Rule&, std::size_t) override {
    Put<std::uint64_t>(x->size());
    for (const auto& [k, v] : *x) {
      Text(k);
      Put(v);
    }
  }
  void String(const FieldInfo&, std::string* x) override { Text(*x); }
  void Strings(const FieldInfo&, std::vector<std::string>* x) override {
    Put<std::uint64_t>(x->size());
    for (const std::string& s : *x) Text(s);
  }
  void Boolean(const FieldInfo&, bool* x) override { Put(static_cast<std::uint8_t>(*x ? 1 : 0)); }
  void Enumeration(const FieldInfo&, int* index, const char* const*, int) override {
    Put(static_cast<std::int32_t>(*index));
  }
  void Nested(const FieldInfo&, const char*, const std::function<void(FieldVisitor&)>& visit) override { visit(*this); }
  void List(const FieldInfo&, const char*, const ListAccess& list) override {
    const std::size_t n = list.size();
    Put<std::uint64_t>(n);
    for (std::size_t i = 0; i < n; ++i) list.visit(i, *this);
  }
  void Map(const FieldInfo&, const char*, const MapAccess& map) override {
    const std::vector<std::string> keys = map.keys();
    Put<std::uint64_t>(keys.size());
    for (const std::string& k : keys) {
      Text(k);
      map.visit(k, *this);
    }
  }

 private:
  template <class T>
  void Put(T v) {
    out_->append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void Text(const std::string& s) {
    Put<std::uint64_t>(s.size());
    out_->append(s);
  }
  std::string* out_;
};

class ByteReader final : public FieldVisitor {
 public:
  ByteReader(const char** p, const char* end) : p_(p), end_(end) {}

 protected:
  void Number(const FieldInfo&, double* x, const Rule&) override { *x = Take<double>(); }
  void Integer(const FieldInfo&, int* x, const Rule&) override { *x = Take<std::int32_t>(); }
  void Vector(const FieldInfo&, double* x, int n, const Rule&) override {
    TakeRaw(x, static_cast<std::size_t>(n) * sizeof(double));
  }
  void Numbers(const FieldInfo&, std::vector<double>* x, const Rule&, std::size_t) override {
    x->resize(Count(sizeof(double)));
    if (!x->empty()) TakeRaw(x->data(), x->size() * sizeof(double));
  }
  void NumberMap(const FieldInfo&, std::map<std::string, double>* x, const Rule&, std::size_t) override {
    x->clear();
    const std::size_t n = Count(2 * sizeof(std::uint64_t));
    for (std::size_t i = 0; i < n; ++i) {
      std::string k = Text();
      (*x)[k] = Take<double>();
    }
  }
  void String(const FieldInfo&, std::string* x) override { *x = Text(); }
  void Strings(const FieldInfo&, std::vector<std::string>* x) override {
    x->resize(Count(sizeof(std::uint64_t)));
    for (std::string& s : *x) s = Text();
  }
  void Boolean(const FieldInfo&, bool* x) override { *x = Take<std::uint8_t>() != 0; }
  void Enumeration(const FieldInfo&, int* index, const char* const*, int n) override {
    const std::int32_t i = Take<std::int32_t>();
    if (i < 0 || i >= n) throw std::runtime_error("field bytes: a choice out of range");
    *index = i;
  }
  void Nested(const FieldInfo&, const char*, const std::function<void(FieldVisitor&)>& visit) override { visit(*this); }
  void List(const FieldInfo&, const char*, const ListAccess& list) override {
    const std::size_t n = Count(1);
    list.resize(n);
    for (std::size_t i = 0; i < n; ++i) list.visit(i, *this);
  }
  void Map(const FieldInfo&, const char*, const MapAccess& map) override {
    const std::size_t n = Count(sizeof(std::uint64_t));
    for (std::size_t i = 0; i < n; ++i) map.visit(Text(), *this);
  }

 private:
  void TakeRaw(void* dst, std::size_t n) {
    if (static_cast<std::size_t>(end_ - *p_) < n) throw std::runtime_error("field bytes: the bytes end early");
    if (n > 0) std::memcpy(dst, *p_, n);
    *p_ += n;
  }
  template <class T>
  T Take() {
    T v;
    TakeRaw(&v, sizeof v);
    return v;
  }
  // a length whose elements (at least `element` bytes each) fit in what is left
  std::size_t Count(std::size_t element) {
    const auto n = Take<std::uint64_t>();
    if (n > static_cast<std::uint64_t>(end_ - *p_) / element)
      throw std::runtime_error("field bytes: a length too long");
    return static_cast<std::size_t>(n);
  }
  std::string Text() {
    std::string s(Count(1), '\0');
    if (!s.empty()) TakeRaw(s.data(), s.size());
    return s;
  }
  const char** p_;
  const char* end_;
};

}  // namespace

void AppendFieldBytes(const std::function<void(FieldVisitor&)>& visit, std::string* out) {
  ByteWriter w(out);
  visit(w);
}

void ReadFieldBytes(const std::function<void(FieldVisitor&)>& visit, const char** p, const char* end) {
  ByteReader r(p, end);
  visit(r);
}

}  // namespace auv::io
