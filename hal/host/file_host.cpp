// Host backend of the file seam over POSIX open/read/write/fsync/rename.
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "hal/file.hpp"

namespace hal {
namespace {

FileResult failure_from_errno() {
  switch (errno) {
    case ENOENT: return {false, "no such file"};
    case EACCES: return {false, "permission denied"};
    case EISDIR: return {false, "is a directory"};
    case ENOTDIR: return {false, "a parent is not a directory"};
    case ENOSPC: return {false, "no space left on device"};
    case EROFS: return {false, "read-only file system"};
    default: return {false, "input/output error"};
  }
}

constexpr FileResult kSuccess{true, ""};

// Splits `path` into its folder ("." when it has none) and its file name, in `folder` (PATH_MAX-sized).
const char* split_path(const char* path, char* folder, std::size_t folder_size) {
  const char* slash = strrchr(path, '/');
  if (slash == nullptr) {
    snprintf(folder, folder_size, ".");
    return path;
  }
  const std::size_t length = slash == path ? 1 : static_cast<std::size_t>(slash - path);
  snprintf(folder, folder_size, "%.*s", static_cast<int>(length), path);
  return slash + 1;
}

// Removes the temporaries `<name>.tmp.<pid>` left beside `path` by writers that were killed mid-write (their
// process is gone); a live writer's temporary is left alone.
void remove_stale_temporaries(const char* folder, const char* name) {
  DIR* directory = opendir(folder);
  if (directory == nullptr) return;
  const std::size_t name_length = strlen(name);
  while (const dirent* entry = readdir(directory)) {
    const char* candidate = entry->d_name;
    if (strncmp(candidate, name, name_length) != 0 || strncmp(candidate + name_length, ".tmp.", 5) != 0) continue;
    char* end = nullptr;
    const long pid = strtol(candidate + name_length + 5, &end, 10);
    if (end == candidate + name_length + 5 || *end != '\0' || pid <= 0) continue;
    if (pid == static_cast<long>(getpid()) || kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    char stale[4096];
    if (snprintf(stale, sizeof stale, "%s/%s", folder, candidate) < static_cast<int>(sizeof stale)) unlink(stale);
  }
  closedir(directory);
}

// Repeats `transfer` (read or write) until `size` bytes have moved, retrying interruptions; stops early when the
// transfer moves nothing (end of file), which the caller reports.
template <class Transfer>
FileResult transfer_all(std::size_t size, std::size_t* done, Transfer transfer) {
  while (*done < size) {
    const ssize_t moved = transfer(*done);
    if (moved < 0 && errno == EINTR) continue;
    if (moved < 0) return failure_from_errno();
    if (moved == 0) return {false, "file changed size while reading"};
    *done += static_cast<std::size_t>(moved);
  }
  return kSuccess;
}

}  // namespace

FileResult file_size(const char* path, std::size_t* size) {
  struct stat info {};
  if (stat(path, &info) != 0) return failure_from_errno();
  if (S_ISDIR(info.st_mode)) return {false, "is a directory"};
  if (!S_ISREG(info.st_mode)) return {false, "not a regular file"};
  *size = static_cast<std::size_t>(info.st_size);
  return kSuccess;
}

FileResult read_file(const char* path, char* buffer, std::size_t size) {
  const int descriptor = open(path, O_RDONLY | O_CLOEXEC);
  if (descriptor < 0) return failure_from_errno();
  std::size_t done = 0;
  FileResult result =
      transfer_all(size, &done, [&](std::size_t offset) { return read(descriptor, buffer + offset, size - offset); });
  // One more byte available means the file grew after its size was taken.
  char extra = 0;
  if (result.ok && read(descriptor, &extra, 1) > 0) result = {false, "file changed size while reading"};
  close(descriptor);
  return result;
}

FileResult AtomicFileWriter::open(const char* path) {
  if (descriptor_ >= 0) return {false, "already open"};
  const int length = snprintf(temporary_, sizeof temporary_, "%s.tmp.%ld", path, static_cast<long>(getpid()));
  if (length < 0 || static_cast<std::size_t>(length) >= sizeof temporary_) return {false, "path too long"};
  snprintf(path_, sizeof path_, "%s", path);
  written_ = 0;
  descriptor_ = ::open(temporary_, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (descriptor_ < 0) return failure_from_errno();
  return kSuccess;
}

FileResult AtomicFileWriter::write(const char* bytes, std::size_t size) {
  if (descriptor_ < 0) return {false, "not open"};
  std::size_t done = 0;
  const FileResult result = transfer_all(
      size, &done, [&](std::size_t offset) { return ::write(descriptor_, bytes + offset, size - offset); });
  if (!result.ok) return result;
  // Starts the disk write of these bytes now, in the background, so that commit()'s flush finds little left to
  // do: a large file's data reaches the disk while its writer computes the rest. Waiting for all but the last
  // 8 MiB to be on its way keeps the dirty pages (and the final flush) bounded, however long the file grows. Only
  // hints; errors surface at the flush.
  constexpr unsigned long long kLag = 8ull << 20;
  if (written_ > kLag) {
    sync_file_range(descriptor_, 0, static_cast<off_t>(written_ - kLag), SYNC_FILE_RANGE_WAIT_BEFORE);
  }
  sync_file_range(descriptor_, static_cast<off_t>(written_), static_cast<off_t>(size), SYNC_FILE_RANGE_WRITE);
  written_ += size;
  return result;
}

FileResult AtomicFileWriter::commit() {
  if (descriptor_ < 0) return {false, "not open"};
  FileResult result = kSuccess;
  if (fsync(descriptor_) != 0) result = failure_from_errno();
  if (close(descriptor_) != 0 && result.ok) result = failure_from_errno();
  descriptor_ = -1;
  if (result.ok && rename(temporary_, path_) != 0) result = failure_from_errno();
  if (!result.ok) {
    unlink(temporary_);
    return result;
  }
  // The rename itself reaches the disk only with the folder's entry: flushed too, so that after a power cut the
  // file is the new one or the old one.
  char folder[4096];
  const char* name = split_path(path_, folder, sizeof folder);
  const int folder_descriptor = ::open(folder, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (folder_descriptor >= 0) {
    fsync(folder_descriptor);
    close(folder_descriptor);
  }
  remove_stale_temporaries(folder, name);
  return result;
}

void AtomicFileWriter::abandon() {
  if (descriptor_ < 0) return;
  close(descriptor_);
  descriptor_ = -1;
  unlink(temporary_);
}

FileResult write_file_atomically(const char* path, const char* bytes, std::size_t size) {
  AtomicFileWriter writer;
  if (const FileResult opened = writer.open(path); !opened.ok) return opened;
  if (const FileResult written = writer.write(bytes, size); !written.ok) return written;
  return writer.commit();
}

}  // namespace hal
