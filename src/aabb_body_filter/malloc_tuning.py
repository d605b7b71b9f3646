"""Keeps freed large buffers inside the process (glibc only).

A node that receives and publishes 12 MB clouds allocates and frees buffers of that size for every
message. By default glibc serves them with fresh mmap()s and hands them back to the kernel, so
every cloud pays for thousands of page faults; with these settings the freed memory is reused."""
import ctypes
import ctypes.util

M_TRIM_THRESHOLD = -1
M_MMAP_THRESHOLD = -3
MMAP_THRESHOLD_MAX = 32 * 1024 * 1024  # glibc's ceiling on 64-bit systems
TRIM_THRESHOLD = 256 * 1024 * 1024


def keep_freed_memory():
    """True when glibc accepted the settings."""
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c"))
        return bool(libc.mallopt(M_MMAP_THRESHOLD, MMAP_THRESHOLD_MAX)) and \
            bool(libc.mallopt(M_TRIM_THRESHOLD, TRIM_THRESHOLD))
    except (OSError, AttributeError):
        return False
