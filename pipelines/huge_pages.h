#pragma once
// Large arrays fault in 4 KB at a time unless the kernel backs them with
// transparent huge pages, which a kernel in "madvise" mode does only for
// memory that asks. glibc asks for its large allocations under the tunable
// glibc.malloc.hugetlb=1, and tunables are read only when a process starts,
// so vlf re-executes itself once with it. On a virtual machine, where a page
// fault is costly, vlf render of the 1.3 M-triangle building's stored field
// went from 12.2 s to 8.1 s (docs/BENCHMARKS.md). Starting twice costs about
// 0.1 s (loading VTK's libraries again), so the ./vlf script sets the
// tunable before the first start.

namespace vlf::cli {

// Returns only when nothing is to be done (the tunable set already, the
// kernel gives huge pages to all memory or none, or exec fails); otherwise the
// process becomes vlf again with the same arguments and the tunable added.
void reexecWithHugePages(char** argv);

} // namespace vlf::cli
