// restart_with_huge_page_malloc: see huge_page_malloc.h.
#include "cli/huge_page_malloc.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#if defined(__linux__)
#include <unistd.h>
#endif

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define HCUT_CLI_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define HCUT_CLI_SANITIZED 1
#endif
#endif

namespace hcut::cli {

#if defined(__linux__) && defined(__GLIBC__) && !defined(HCUT_CLI_SANITIZED) && \
    (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 35))

namespace {

constexpr const char* kTunable = "glibc.malloc.hugetlb";
constexpr const char* kRestarted = "HCUT_HUGE_PAGES_RESTARTED";

bool env_is(const char* name, const char* value) {
  const char* v = std::getenv(name);
  return v && !std::strcmp(v, value);
}

bool env_contains(const char* name, const char* part) {
  const char* v = std::getenv(name);
  return v && std::strstr(v, part);
}

// "always" or "madvise" selected in /sys/kernel/mm/transparent_hugepage/enabled.
bool kernel_offers_huge_pages() {
  std::FILE* f = std::fopen("/sys/kernel/mm/transparent_hugepage/enabled", "r");
  if (!f) return false;
  char line[128] = {0};
  const bool read = std::fgets(line, sizeof line, f) != nullptr;
  std::fclose(f);
  return read && (std::strstr(line, "[always]") || std::strstr(line, "[madvise]"));
}

}  // namespace

void restart_with_huge_page_malloc(char** argv) {
  if (std::getenv(kRestarted) || env_is("HCUT_HUGE_PAGES", "0") || env_contains("GLIBC_TUNABLES", kTunable) ||
      env_contains("LD_PRELOAD", "vgpreload") || !kernel_offers_huge_pages())
    return;
  std::string tunables = std::string(kTunable) + "=1";
  if (const char* old = std::getenv("GLIBC_TUNABLES"); old && *old) tunables = std::string(old) + ":" + tunables;
  // The mark first: should the new process not take the tunable, it must not restart again.
  if (setenv(kRestarted, "1", 1) != 0 || setenv("GLIBC_TUNABLES", tunables.c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
  // Not restarted (no /proc, say): go on as before, with the environment as it was.
  unsetenv(kRestarted);
  if (const std::size_t colon = tunables.rfind(':'); colon != std::string::npos)
    setenv("GLIBC_TUNABLES", tunables.substr(0, colon).c_str(), 1);
  else
    unsetenv("GLIBC_TUNABLES");
}

#else

void restart_with_huge_page_malloc(char**) {}

#endif

}  // namespace hcut::cli
