#pragma once
/// glibc malloc tunables for camstick's heap. The filters, the smoother and the simulator
/// allocate and free arrays of tens to hundreds of MB per dataset; every page of fresh
/// memory is zeroed by the kernel on first touch, and on a paravirtualised VM a page
/// fault costs microseconds. Four tunables cut that work (on the 2-core development VM,
/// hugetlb made 4x fewer page faults, and the other three cut the oracle reproduce's
/// system time by another 40 %, bench/time_reproduce.sh):
///   glibc.malloc.hugetlb=1           back the heap with 2 MB pages;
///   glibc.malloc.mmap_max=0          large blocks from the heap too, not from mmap, whose
///                                    pages munmap gives back on every free;
///   glibc.malloc.trim_threshold=2^40 keep freed memory for the next allocation;
///   glibc.malloc.arena_max=1         one heap for all threads, since a thread's own heap
///                                    is unmapped whole once it is empty.
/// So a camstick process keeps its peak heap until it exits (about 1.1 GB for the oracle
/// reproduce). glibc reads tunables only at start-up, so the program must be executed
/// with them: the launcher (`camstick`, cli/launcher/main.cpp) sets them and executes the
/// program (`camstick-main`) once; a program started otherwise (directly, or by a tool
/// that runs /proc/self/exe) sets them and executes itself again. The numbers computed
/// do not change. Only the C library and std::string are used here: the launcher links
/// nothing else.
namespace camstick::cli {

/// Adds to GLIBC_TUNABLES each of the tunables above that it does not name and whose
/// environment alias (MALLOC_MMAP_MAX_, MALLOC_TRIM_THRESHOLD_, MALLOC_ARENA_MAX) is not
/// set (a user's own setting of one, e.g. glibc.malloc.hugetlb=0, is kept), unless the calling process is
/// in glibc's secure mode (set-id or file capabilities, where glibc drops tunables; the
/// image it executes is not checked). When it adds any, it marks the environment with
/// this process's pid (an exec keeps the pid; a child that inherits the mark has
/// another), so that the executed image knows to undo it. Returns whether it changed the
/// environment.
bool add_heap_tunables();

/// Puts GLIBC_TUNABLES back as the user had it and removes the mark: after a failed exec,
/// and in the executed image (so that the processes camstick spawns, e.g. roscore, see the
/// user's environment).
void restore_user_tunables();

/// Names the process after argv[0] (not after the executed file, camstick-main or "exe"
/// after an exec of /proc/self/exe). Then, in an image that add_heap_tunables's exec
/// started (the mark is this pid): restores the user's tunables and returns. Otherwise
/// adds the tunables and re-executes /proc/self/exe with `argv`. Returns when nothing was
/// to be done, after that clean-up, or when the exec failed (then the environment is as
/// before and the run goes on with glibc's defaults). Under valgrind /proc/self/exe is
/// valgrind's tool: run the launcher with valgrind --trace-children=yes.
void reexec_with_heap_tunables(char** argv);

}  // namespace camstick::cli
