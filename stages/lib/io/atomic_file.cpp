#include "io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "io/errors.h"

namespace io {

std::filesystem::path temporary_path(const std::filesystem::path& target) {
  return target.string() + ".tmp" + std::to_string(::getpid());
}

void commit_file(const std::filesystem::path& temporary, const std::filesystem::path& target) {
  const int fd = ::open(temporary.c_str(), O_RDONLY);
  if (fd < 0 || ::fsync(fd) != 0) {
    const std::string why = std::strerror(errno);
    if (fd >= 0) ::close(fd);
    std::filesystem::remove(temporary);
    throw RunError("cannot sync " + temporary.string() + ": " + why);
  }
  ::close(fd);
  std::error_code ec;
  std::filesystem::rename(temporary, target, ec);
  if (ec) {
    std::filesystem::remove(temporary);
    throw RunError("cannot rename " + temporary.string() + " to " + target.string() + ": " +
                   ec.message());
  }
}

void write_text_atomic(const std::filesystem::path& target, const std::string& text) {
  const auto tmp = temporary_path(target);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(tmp);
      throw RunError("cannot write " + target.string() + " (disk full or not writable)");
    }
  }
  commit_file(tmp, target);
}

void require_writable_parent(const std::filesystem::path& target) {
  auto parent = target.parent_path();
  if (parent.empty()) parent = ".";
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec || ::access(parent.c_str(), W_OK) != 0)
    throw InputError(target.string() + ": output directory " + parent.string() +
                     " cannot be created or written");
  // access() says yes to root everywhere (e.g. /proc): create the temporary for real, so that an
  // output that cannot be written is bad input now, not a failure after hours of work.
  const auto probe = temporary_path(target).string() + ".probe";
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
  if (fd < 0) {
    const std::string why = std::strerror(errno);
    throw InputError(target.string() + ": output directory " + parent.string() +
                     " cannot be created or written (" + why + ")");
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace io

namespace io {

void write_bytes_atomic(const std::filesystem::path& target, const std::vector<char>& bytes) {
  write_text_atomic(target, std::string(bytes.begin(), bytes.end()));
}

std::vector<char> read_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open file");
  return std::vector<char>((std::istreambuf_iterator<char>(in)), {});
}

std::filesystem::path csv_folder_beside(const std::filesystem::path& target,
                                        const std::string& csv_folder,
                                        const std::string& csv_file) {
  require_writable_parent(target);
  const auto dir = target.parent_path() / csv_folder;
  require_writable_parent(dir / csv_file);
  return dir;
}

}  // namespace io
