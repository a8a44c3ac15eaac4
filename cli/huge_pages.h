#pragma once
/// Transparent huge pages for camstick's heap. The filters, the smoother and the
/// simulator allocate and free arrays of tens of MB per run; with 4 KB pages each first
/// touch is a page fault, and on a paravirtualised VM a fault costs microseconds (a fifth
/// of the oracle reproduce's time on the 2-core development VM). glibc's malloc advises
/// the kernel to back its memory with 2 MB pages when the tunable glibc.malloc.hugetlb=1
/// is set, and it reads tunables only at start-up, so the program must be executed with
/// it. The launcher (`camstick`, cli/launcher/main.cpp) sets it and executes the program
/// (`camstick-main`) once; a program started otherwise (directly, or by a tool that runs
/// /proc/self/exe) sets it and executes itself again. The numbers computed do not change.
/// Only the C library and std::string are used here: the launcher links nothing else.
namespace camstick::cli {

/// When GLIBC_TUNABLES does not name glibc.malloc.hugetlb (a user's own setting, e.g.
/// glibc.malloc.hugetlb=0, is kept) and the calling process is not in glibc's secure mode
/// (set-id or file capabilities, where glibc drops the tunable; the image it executes is
/// not checked), adds glibc.malloc.hugetlb=1 to it and marks the environment with this
/// process's pid (an exec keeps the pid; a child that inherits the mark has another), so
/// that the executed image knows to undo it. Returns whether it changed the environment.
bool add_huge_pages_tunable();

/// Puts GLIBC_TUNABLES back as the user had it and removes the mark: after a failed exec,
/// and in the executed image (so that the processes camstick spawns, e.g. roscore, see the
/// user's environment).
void restore_user_tunables();

/// Names the process after argv[0] (not after the executed file, camstick-main or "exe"
/// after an exec of /proc/self/exe). Then, in an image that add_huge_pages_tunable's exec
/// started (the mark is this pid): restores the user's tunables and returns. Otherwise
/// adds the tunable and re-executes /proc/self/exe with `argv`. Returns when nothing was to be done, after that clean-up,
/// or when the exec failed (then the environment is as before and the run goes on with
/// small pages). Under valgrind /proc/self/exe is valgrind's tool: run camstick-main with
/// GLIBC_TUNABLES=glibc.malloc.hugetlb=0.
void reexec_with_huge_pages(char** argv);

}  // namespace camstick::cli
