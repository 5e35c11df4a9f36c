#pragma once
// posix_spawn attributes for a child process that must start with the default actions of
// SIGINT and SIGTERM (grainlab's own handlers, or their being ignored while it waits, are
// not the child's), so that Ctrl-C stops the child as it would on its own.
#include <spawn.h>

#include <csignal>

namespace grainlab {

class DefaultSignalsInChild {
  public:
    DefaultSignalsInChild() {
        posix_spawnattr_init(&attributes_);
        sigset_t defaults;
        sigemptyset(&defaults);
        sigaddset(&defaults, SIGINT);
        sigaddset(&defaults, SIGTERM);
        posix_spawnattr_setsigdefault(&attributes_, &defaults);
        posix_spawnattr_setflags(&attributes_, POSIX_SPAWN_SETSIGDEF);
    }
    ~DefaultSignalsInChild() { posix_spawnattr_destroy(&attributes_); }
    DefaultSignalsInChild(const DefaultSignalsInChild&) = delete;
    DefaultSignalsInChild& operator=(const DefaultSignalsInChild&) = delete;

    const posix_spawnattr_t* get() const { return &attributes_; }

  private:
    posix_spawnattr_t attributes_;
};

}  // namespace grainlab
