#include "grainlab/io/folder_lock.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "grainlab/core/errors.hpp"

namespace grainlab::io {

FolderLock::FolderLock(const std::filesystem::path& folder) {
    const std::filesystem::path file = folder / ".grainlab-lock";
    fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0)
        throw InputError(fmt::format("{}: cannot open the folder's lock file: {}", file.string(),
                                     std::strerror(errno)));
    // A POSIX record lock: the kernel tells who holds it (F_GETLK), so the file stays empty
    // and the folder's files the same from run to run.
    struct flock whole {};
    whole.l_type = F_WRLCK;
    whole.l_whence = SEEK_SET;
    if (::fcntl(fd_, F_SETLK, &whole) == 0) return;
    const int error = errno;
    struct flock holder = whole;
    const bool known = ::fcntl(fd_, F_GETLK, &holder) == 0 && holder.l_type != F_UNLCK;
    ::close(fd_);
    fd_ = -1;
    if (error == EACCES || error == EAGAIN)
        throw InputError(fmt::format(
            "{}: another grainlab run (pid {}) is writing here; wait for it or choose another "
            "folder",
            folder.string(), known ? std::to_string(holder.l_pid) : std::string("?")));
    throw InputError(
        fmt::format("{}: cannot lock the folder: {}", folder.string(), std::strerror(error)));
}

FolderLock::~FolderLock() {
    if (fd_ >= 0) ::close(fd_);  // closing releases the lock
}

}  // namespace grainlab::io
