// How fillerpack_bench prints a result: a human-readable block (every number with
// its unit) or one CSV row whose header names the unit of each column.
#pragma once

#include <cstdio>

#include "bench_measure.h"

namespace bench {

void print_report(std::FILE* out, const BenchResult& r);
void print_csv_header(std::FILE* out);
void print_csv_row(std::FILE* out, const BenchResult& r);

}  // namespace bench
