#include "src/output_files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "model/errors.hpp"
#include "src/image.hpp"

namespace fixel::host {
namespace fs = std::filesystem;
namespace {

std::runtime_error write_error(const std::string& user_path, int err) {
  return std::runtime_error("cannot write " + user_path + ": " + std::strerror(err));
}

// Where writing `path` should land: `path` itself, or the end of its symlink chain.
// Refuses (InputError) an existing destination that is not a regular file: renaming
// over it would replace a device node, a fifo or a directory.
std::string resolve_target(const std::string& path) {
  if (path.empty()) throw InputError("output path is empty");
  std::string p = path;
  for (int hops = 0; hops < 40; ++hops) {
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0) return p;  // not there yet (a missing folder shows on open)
    if (S_ISREG(st.st_mode)) return p;
    if (!S_ISLNK(st.st_mode))
      throw InputError(path + ": " + file_kind(st.st_mode) +
                       " (not a regular file); refusing to replace it");
    char buf[4096];
    const ssize_t n = ::readlink(p.c_str(), buf, sizeof buf - 1);
    if (n < 0) throw write_error(path, errno);
    const fs::path link(std::string(buf, static_cast<size_t>(n)));
    p = (link.is_absolute() ? link : fs::path(p).parent_path() / link).string();
  }
  throw write_error(path, ELOOP);
}

bool fault(int& count, int at) { return at != 0 && ++count == at; }

}  // namespace

OutputFaults& output_faults() {
  static OutputFaults f;
  return f;
}

OutputFiles::~OutputFiles() {
  if (!committed_) discard();
}

void OutputFiles::discard() noexcept {
  for (const auto& e : entries_) ::unlink(e.tmp.c_str());
  entries_.clear();
  // Deepest first; rmdir only removes what is empty, so nothing else is lost.
  for (auto it = created_dirs_.rbegin(); it != created_dirs_.rend(); ++it) ::rmdir(it->c_str());
  created_dirs_.clear();
}

void OutputFiles::make_dirs(const std::string& dir) {
  if (dir.empty()) throw InputError("output folder is empty");
  std::vector<fs::path> missing;
  for (fs::path p = fs::path(dir).lexically_normal(); !p.empty(); p = p.parent_path()) {
    std::error_code ec;
    if (fs::exists(fs::symlink_status(p, ec)) || p == p.parent_path()) break;
    missing.push_back(p);
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (::mkdir(it->c_str(), 0777) != 0 && errno != EEXIST)
      throw std::runtime_error("cannot create folder " + it->string() + ": " +
                               std::strerror(errno));
    created_dirs_.push_back(it->string());
  }
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0) throw write_error(dir, errno);
  if (!S_ISDIR(st.st_mode)) throw InputError(dir + ": " + file_kind(st.st_mode) + ", not a folder");
}

std::string OutputFiles::stage(const std::string& final_path) {
  const std::string target = resolve_target(final_path);
  std::string tmp =
      target + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(entries_.size());
  entries_.push_back({final_path, target, tmp, ""});
  return tmp;
}

void OutputFiles::write_bytes(const std::string& final_path, const void* data, size_t size) {
  const std::string tmp = stage(final_path);
  const std::string target = entries_.back().target;
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) {
    const int err = errno;
    entries_.pop_back();
    throw write_error(final_path, err);
  }
  int err = 0;
  struct stat old {};
  if (::stat(target.c_str(), &old) == 0) (void)::fchmod(fd, old.st_mode & 07777);  // keep its mode
  OutputFaults& faults = output_faults();
  if (fault(faults.writes, faults.write_at)) err = faults.err;
  for (const char* p = static_cast<const char*>(data); err == 0 && size > 0;) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      err = n < 0 ? errno : EIO;
      break;
    }
    p += n, size -= static_cast<size_t>(n);
  }
  if (::close(fd) != 0 && err == 0) err = errno;  // NFS and friends report late
  if (err != 0) throw write_error(final_path, err);  // the destructor removes tmp
}

void OutputFiles::write_png(const std::string& final_path, const Image& img) {
  const std::vector<std::uint8_t> bytes = encode_png(img);
  write_bytes(final_path, bytes.data(), bytes.size());
}

void OutputFiles::write_text(const std::string& final_path, const std::string& text) {
  write_bytes(final_path, text.data(), text.size());
}

void OutputFiles::commit() {
  OutputFaults& faults = output_faults();
  size_t done = 0;
  int err = 0;
  for (; done < entries_.size() && err == 0; ++done) {
    Entry& e = entries_[done];
    struct stat st {};
    if (::lstat(e.target.c_str(), &st) == 0) {
      e.backup = e.target + ".old-" + std::to_string(::getpid()) + "-" + std::to_string(done);
      if (::rename(e.target.c_str(), e.backup.c_str()) != 0) {
        err = errno;
        e.backup.clear();
        break;
      }
    }
    if (fault(faults.renames, faults.rename_at))
      err = faults.err;
    else if (::rename(e.tmp.c_str(), e.target.c_str()) != 0)
      err = errno;
    if (err != 0) break;
  }
  if (err == 0) {
    for (const auto& e : entries_)
      if (!e.backup.empty()) ::unlink(e.backup.c_str());
    committed_ = true;
    return;
  }
  // Roll back: the failed entry and every installed one get their old file back.
  const std::string failed = entries_[done].user_path;
  for (size_t i = done + 1; i-- > 0;) {
    const Entry& e = entries_[i];
    if (i < done) ::unlink(e.target.c_str());  // the new file
    if (!e.backup.empty()) ::rename(e.backup.c_str(), e.target.c_str());
  }
  discard();
  throw write_error(failed, err);
}

std::vector<std::string> sweep_folder_names(const std::vector<std::string>& scenes) {
  std::vector<std::vector<std::string>> parts;  // reversed: stem, parent, grandparent...
  for (const auto& s : scenes) {
    const fs::path p = fs::absolute(s).lexically_normal();
    std::vector<std::string> v{p.stem().string()};
    for (fs::path d = p.parent_path(); d.has_filename(); d = d.parent_path())
      v.push_back(d.filename().string());
    parts.push_back(v);
  }
  std::vector<size_t> depth(scenes.size(), 1);
  auto name = [&](size_t i) {
    std::string n;
    for (size_t k = depth[i]; k-- > 0;) n += (n.empty() ? "" : "-") + parts[i][k];
    return n;
  };
  for (bool changed = true; changed;) {
    changed = false;
    std::map<std::string, std::vector<size_t>> by;
    for (size_t i = 0; i < scenes.size(); ++i) by[name(i)].push_back(i);
    for (const auto& [n, v] : by) {
      if (v.size() < 2) continue;
      bool longer = false;
      for (size_t i : v) {
        if (depth[i] < parts[i].size()) {
          ++depth[i];
          longer = true;
        }
      }
      changed = changed || longer;
      if (!longer)
        throw InputError(scenes[v[1]] + ": scene given twice (with " + scenes[v[0]] +
                         "); its results would overwrite each other in " + n + "/");
    }
  }
  std::vector<std::string> out;
  for (size_t i = 0; i < scenes.size(); ++i) out.push_back(name(i));
  return out;
}

void make_dirs(const std::string& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create directory " + dir + ": " + ec.message());
}

}  // namespace fixel::host
