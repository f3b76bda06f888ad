#pragma once
/// @file compare_tables.hpp
/// The tables of `auvtune compare`: every run of a suite table beside the paper's published
/// numbers, its claimed improvements and its qualitative claims, as Markdown and as JSON.

#include <string>

#include "auv/eval/suite_run.hpp"
#include "auv/io/json.hpp"
#include "auv/suite.hpp"

namespace auv::report {

/// Markdown of one table (deterministic: no timings).
std::string TableMarkdown(const Suite& suite, const eval::TableResult& table);
/// The stamped JSON of one table: runs, paper values, improvements, claims (with timings).
io::Json TableJson(const Suite& suite, const eval::TableResult& table, const eval::CompareResult& all);
/// Moves what differs between two runs of the same inputs out of a compare report: the git
/// revision, the wall times (the suite's and each run's) and the thread count. Returns them as an
/// object; what is left depends only on the inputs (compare writes the stamps to stamps.json).
io::Json SplitStamps(io::Json* table_json);

}  // namespace auv::report
