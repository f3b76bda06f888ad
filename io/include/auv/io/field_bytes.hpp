#pragma once
/// @file field_bytes.hpp
/// Field tables (fields.hpp) as bytes: the one binary form of every struct that crosses between
/// processes (the run records and search starts that MPI ranks exchange). It walks the same table
/// as the JSON reader and writer, so a field added to a struct travels without a second format.
///
/// Layout, in table order: a number is its 8 bytes, an integer or a choice 4, a flag 1; a text, a
/// list or a map is its length (8 bytes) followed by its elements (a map's: key, then value). The
/// bytes hold no names and no rules: they are for processes of one build, never for files.

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>

#include "auv/fields.hpp"

namespace auv::io {

/// Appends the fields `visit` walks to `out`.
void AppendFieldBytes(const std::function<void(FieldVisitor&)>& visit, std::string* out);
/// Reads the fields `visit` walks from [*p, end) and advances *p past them; throws
/// std::runtime_error when the bytes end early or hold an impossible length (the struct is then
/// partly overwritten).
void ReadFieldBytes(const std::function<void(FieldVisitor&)>& visit, const char** p, const char* end);

template <class S>
void AppendBytes(S& s, std::string* out) {
  AppendFieldBytes([&s](FieldVisitor& v) { s.VisitFields(v); }, out);
}
template <class S>
void ReadBytes(const char** p, const char* end, S* s) {
  ReadFieldBytes([s](FieldVisitor& v) { s->VisitFields(v); }, p, end);
}

}  // namespace auv::io
