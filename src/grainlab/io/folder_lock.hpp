#pragma once
// An output folder held by one run at a time: an exclusive POSIX record lock (fcntl F_SETLK)
// on the empty file OUTDIR/.grainlab-lock, taken before the run writes anything there and
// released by the kernel when the process ends, however it ends (a kill -9 leaves no stale
// lock). A second run learns the holder's pid from the kernel (F_GETLK) for its message.
#include <filesystem>

namespace grainlab::io {

class FolderLock {
  public:
    // Throws InputError "<folder>: another grainlab run (pid N) is writing here" when a live
    // process holds the folder, or when the lock file cannot be opened (with the reason).
    explicit FolderLock(const std::filesystem::path& folder);
    ~FolderLock();
    FolderLock(const FolderLock&) = delete;
    FolderLock& operator=(const FolderLock&) = delete;

  private:
    int fd_ = -1;
};

}  // namespace grainlab::io
