#pragma once
// Counts global operator new calls, so tests can prove that a hot path does not allocate.

namespace auv::test {

/// Number of global operator new calls in this process so far.
long AllocationCount();

}  // namespace auv::test
