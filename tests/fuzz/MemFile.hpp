// MemFile: one fuzz input as an anonymous in-memory file (Linux memfd), named by a path the
// loaders can open. The loaders under test only offer load-from-path (loadInstance, loadPlan,
// loadSweepConfig), and the path is where their read and their JSON-error messages happen; going
// through a memfd exercises exactly that code without an API change and without touching disk.
#pragma once
#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace mrcr::fuzz {

class MemFile {
 public:
  MemFile(const std::uint8_t* data, std::size_t size) : fd_(::memfd_create("mrcr-fuzz-input", MFD_CLOEXEC)) {
    // Not a finding about the engine: the harness itself cannot work, so stop loudly.
    if (fd_ < 0) std::abort();
    for (std::size_t done = 0; done < size;) {
      const ssize_t n = ::write(fd_, data + done, size - done);
      if (n <= 0) std::abort();
      done += static_cast<std::size_t>(n);
    }
  }
  MemFile(const MemFile&) = delete;
  MemFile& operator=(const MemFile&) = delete;
  ~MemFile() { ::close(fd_); }

  // Opening this path gives a new file description at offset 0 on the same contents.
  std::string path() const { return "/proc/self/fd/" + std::to_string(fd_); }

 private:
  int fd_;
};

}  // namespace mrcr::fuzz
