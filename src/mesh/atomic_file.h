// A file written through a temporary file in the same folder and renamed onto its path when
// complete, so that a failure, an exception or a crash never leaves a partial file behind.
#pragma once

#include <cstddef>
#include <string>

namespace hcut {

class AtomicFile {
 public:
  // Creates the temporary file next to `path`. Throws hcut::InputError("<path>: ...") when `path`
  // names no file or the folder cannot be written.
  explicit AtomicFile(const std::string& path);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  // Removes the temporary file unless commit() succeeded.
  ~AtomicFile();

  // Appends n bytes. Throws hcut::InputError on failure.
  void write(const char* data, std::size_t n);
  // Flushes the file to disk, gives it the usual permissions (umask) and renames it onto the
  // path. Throws hcut::InputError on failure (the temporary file is then removed).
  void commit();

 private:
  [[noreturn]] void fail(int err) const;

  std::string path_, tmp_;
  int fd_ = -1;
};

}  // namespace hcut
