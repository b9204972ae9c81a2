// The hcut command on transparent huge pages: glibc's malloc advises its fresh memory as huge
// pages (MADV_HUGEPAGE) when the tunable glibc.malloc.hugetlb=1 is set, which it reads only at
// the start of a process. The geodesic engine's own buffers are advised already
// (geodesic/bulk_memory.h); this gives the same to everything else (the mesh, the cut, the
// parameterization's matrices, OpenMesh's and Eigen's arrays), whose 4 KB page faults cost on
// this kind of virtual machine about as much as writing the pages (docs/performance.md, "Edge
// summaries on a second thread (issue 15/21)").
#pragma once

namespace hcut::cli {

// Runs this program again (same arguments, /proc/self/exe) with glibc.malloc.hugetlb=1 added to
// GLIBC_TUNABLES, and so never returns, unless that is done already, cannot be done or is not
// wanted: not Linux with glibc 2.35 or later, a sanitizer build, under valgrind (which would then
// not see the program), the kernel offers no transparent huge pages, HCUT_HUGE_PAGES=0 in the
// environment, GLIBC_TUNABLES names the tunable already, or this is the restarted process. Then it
// returns and the program goes on as it is.
void restart_with_huge_page_malloc(char** argv);

}  // namespace hcut::cli
