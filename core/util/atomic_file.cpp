#include "core/util/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <cstring>
#include <fstream>
#include <random>
#include <string>

#include "core/util/error.h"

namespace spud {
namespace {

std::string sysError(const std::string& what, const std::filesystem::path& p) {
  return what + " " + p.string() + ": " + std::strerror(errno);
}

void writeAll(int fd, std::string_view content, const std::filesystem::path& tmp) {
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw Error(sysError("cannot write", tmp));
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
}

// Temporary files of `path` left by a writer that was killed (".<name>.tmp-<pid>-<n>" whose
// process no longer exists): removed before the next write, so crashes do not pile up
// hidden files in a session folder. Files of live processes (a concurrent writer) stay.
void removeStaleTemporaries(const std::filesystem::path& dir, const std::string& name) {
  std::string prefix = ".";
  prefix += name;
  prefix += ".tmp-";
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string f = e.path().filename().string();
    if (f.rfind(prefix, 0) != 0) continue;
    char* end = nullptr;
    const long pid = std::strtol(f.c_str() + prefix.size(), &end, 10);
    if (end == f.c_str() + prefix.size() || *end != '-' || pid <= 0) continue;
    if (pid == ::getpid() || ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    std::filesystem::remove(e.path(), ec);
  }
}

}  // namespace

std::filesystem::path temporaryPathFor(const std::filesystem::path& path) {
  const std::filesystem::path dir = path.parent_path().empty() ? "." : path.parent_path();
  removeStaleTemporaries(dir, path.filename().string());
  std::random_device rd;
  std::string tmpName = ".";  // appended piecewise: GCC 12 warns falsely on "." + ... (-Wrestrict)
  tmpName += path.filename().string();
  tmpName += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(rd());
  return dir / tmpName;
}

void syncFile(const std::filesystem::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw Error(sysError("cannot open", file));
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) throw Error(sysError("cannot flush", file));
}

void syncFolder(const std::filesystem::path& folder) {
  const int fd = ::open((folder.empty() ? std::filesystem::path(".") : folder).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

void writeFileAtomically(const std::filesystem::path& path, std::string_view content) {
  // In the same folder, so rename() stays on one file system.
  const std::filesystem::path tmp = temporaryPathFor(path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(sysError("cannot create", tmp));
  try {
    writeAll(fd, content, tmp);
    if (::fsync(fd) != 0) throw Error(sysError("cannot flush", tmp));
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  if (::close(fd) != 0) {
    ::unlink(tmp.c_str());
    throw Error(sysError("cannot close", tmp));
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string msg = sysError("cannot replace", path);
    ::unlink(tmp.c_str());
    throw Error(msg);
  }
  // Make the rename itself durable.
  syncFolder(path.parent_path());
}

std::string readFile(const std::filesystem::path& path, std::uintmax_t maxBytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot open the file for reading");
  const auto tooLarge = [&](std::uintmax_t bytes) {
    return InputError(path.string(), "the file is " + std::to_string(bytes) + " bytes, more than the " + std::to_string(maxBytes) +
                                         " bytes a text file SpudLab reads may hold; this is not a session, table or case file");
  };
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > maxBytes) throw tooLarge(size);
  // Read in blocks with the limit checked as it grows: the size above may be unknown (a
  // pipe) or the file may grow while it is read.
  std::string text;
  char block[1 << 16];
  while (in) {
    in.read(block, sizeof block);
    text.append(block, static_cast<std::size_t>(in.gcount()));
    if (text.size() > maxBytes) throw tooLarge(text.size());
  }
  if (in.bad()) throw InputError(path.string(), "read error");
  return text;
}

}  // namespace spud
