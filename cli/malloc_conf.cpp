// The `rivulet` process's allocator settings: jemalloc (linked into the executable, so it is
// malloc for every library in the process) reads this string when it starts.
//
// A 2K frame's working memory (the level set, the mesher's lists, Embree's BVH, the plate, the
// AOV planes, the traced samples, the output) is about a gigabyte, touched once per frame. With
// 4 KiB pages the kernel's page faults cost a fifth of a comp on this project's machines
// (docs/benchmarks.md), so every jemalloc mapping is advised onto transparent huge pages
// (`thp:always`, which Debian's default THP mode "madvise" honours), its own metadata too.
// Sanitizer builds do not link jemalloc (their runtimes own malloc); there the string is unread.
extern "C" {
// NOLINTNEXTLINE: the name jemalloc looks for
const char* malloc_conf = "thp:always,metadata_thp:auto";
}
