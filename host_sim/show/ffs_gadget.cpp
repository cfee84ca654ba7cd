#include "show/ffs_gadget.hpp"

#include <fcntl.h>
#include <linux/usb/ch9.h>
#include <linux/usb/functionfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>

namespace fixel::ffs {

namespace {

void le16(std::vector<uint8_t>& v, uint16_t x) { v.push_back(uint8_t(x)); v.push_back(uint8_t(x >> 8)); }
void le32(std::vector<uint8_t>& v, uint32_t x) { for (int i = 0; i < 4; ++i) v.push_back(uint8_t(x >> (8 * i))); }
void patch32(std::vector<uint8_t>& v, size_t at, uint32_t x) { for (int i = 0; i < 4; ++i) v[at + i] = uint8_t(x >> (8 * i)); }

bool write_all(int fd, const std::vector<uint8_t>& v) {
  return ::write(fd, v.data(), v.size()) == static_cast<ssize_t>(v.size());
}

}  // namespace

std::vector<uint8_t> descriptors(const std::vector<Endpoint>& eps, uint32_t flags) {
  std::vector<uint8_t> d;
  const uint32_t per_speed = static_cast<uint32_t>(1 + eps.size());
  le32(d, FUNCTIONFS_DESCRIPTORS_MAGIC_V2);
  le32(d, 0);  // length, patched below
  le32(d, FUNCTIONFS_HAS_FS_DESC | FUNCTIONFS_HAS_HS_DESC | flags);
  le32(d, per_speed);
  le32(d, per_speed);
  for (uint16_t max_packet : {uint16_t{64}, uint16_t{512}}) {
    for (uint8_t b : {uint8_t{9}, uint8_t{USB_DT_INTERFACE}, uint8_t{0}, uint8_t{0}, static_cast<uint8_t>(eps.size()),
                      uint8_t{USB_CLASS_VENDOR_SPEC}, uint8_t{USB_SUBCLASS_VENDOR_SPEC}, uint8_t{0xFF}, uint8_t{1}})
      d.push_back(b);
    uint8_t number = 1;  // the UDC assigns the real addresses
    for (const Endpoint& e : eps) {
      d.push_back(7);
      d.push_back(USB_DT_ENDPOINT);
      d.push_back(static_cast<uint8_t>(number++ | (e.in ? USB_DIR_IN : USB_DIR_OUT)));
      d.push_back(e.type);
      le16(d, max_packet);
      d.push_back(e.type == USB_ENDPOINT_XFER_INT ? 4 : 0);  // bInterval
    }
  }
  patch32(d, 4, static_cast<uint32_t>(d.size()));
  return d;
}

std::vector<uint8_t> strings(const std::string& interface_name) {
  std::vector<uint8_t> s;
  le32(s, FUNCTIONFS_STRINGS_MAGIC);
  le32(s, 0);
  le32(s, 1);  // strings per language
  le32(s, 1);  // languages
  le16(s, 0x0409);
  for (char c : interface_name) s.push_back(static_cast<uint8_t>(c));
  s.push_back(0);
  patch32(s, 4, static_cast<uint32_t>(s.size()));
  return s;
}

bool parse_fault(const std::string& text, const std::string& udc_file, Fault* out) {
  const size_t eq = text.find('=');
  const std::string kind = text.substr(0, eq);
  out->at = eq == std::string::npos ? 0 : std::strtoull(text.c_str() + eq + 1, nullptr, 10);
  out->udc_file = udc_file;
  if (kind == "none") out->kind = Fault::none;
  else if (kind == "unbind") out->kind = Fault::unbind;
  else if (kind == "halt") out->kind = Fault::halt;
  else if (kind == "stop") out->kind = Fault::stop;
  else if (kind == "stall-request") out->kind = Fault::stall_request;
  else if (kind == "no-bulk-out") out->kind = Fault::no_bulk_out;
  else if (kind == "interrupt-out") out->kind = Fault::interrupt_out;
  else return false;
  return true;
}

bool parse_args(int argc, char** argv, const char* tag, const char* program, const char* out_file, Fault* fault) {
  if ((argc == 4 || argc == 6) && (argc == 4 || parse_fault(argv[4], argv[5], fault))) return true;
  std::printf("%s-ERROR usage: %s <functionfs-mount> <%s> <ready-file> [<fault> <gadget-UDC-file>]\n", tag, program,
              out_file);
  return false;
}

bool announce_ready(const char* ready_file, const char* tag) {
  if (!write_file(ready_file, "1\n", 2)) {
    std::printf("%s-ERROR cannot write %s\n", tag, ready_file);
    return false;
  }
  std::printf("%s-READY\n", tag);
  std::fflush(stdout);
  return true;
}

std::vector<Endpoint> endpoints_for(const Fault& f, bool with_in) {
  std::vector<Endpoint> eps;
  if (with_in) eps.push_back({true, USB_ENDPOINT_XFER_BULK});
  if (f.kind != Fault::no_bulk_out)
    eps.push_back({false, f.kind == Fault::interrupt_out ? uint8_t{USB_ENDPOINT_XFER_INT} : uint8_t{USB_ENDPOINT_XFER_BULK}});
  return eps;
}

bool open_function(const std::string& mount, const std::vector<uint8_t>& descs, const std::vector<uint8_t>& strs,
                   size_t n_eps, const char* tag, int* ep0, std::vector<int>* ep_fds) {
  *ep0 = ::open((mount + "/ep0").c_str(), O_RDWR);
  if (*ep0 < 0) { std::printf("%s-ERROR open %s/ep0: %s\n", tag, mount.c_str(), std::strerror(errno)); return false; }
  if (!write_all(*ep0, descs)) { std::printf("%s-ERROR descriptors refused: %s\n", tag, std::strerror(errno)); return false; }
  if (!write_all(*ep0, strs)) { std::printf("%s-ERROR strings refused: %s\n", tag, std::strerror(errno)); return false; }
  for (size_t i = 1; i <= n_eps; ++i) {
    const std::string p = mount + "/ep" + std::to_string(i);
    const int fd = ::open(p.c_str(), O_RDWR);
    if (fd < 0) { std::printf("%s-ERROR open %s: %s\n", tag, p.c_str(), std::strerror(errno)); return false; }
    ep_fds->push_back(fd);
  }
  return true;
}

void stall(int ep0, bool in) {
  uint8_t b = 0;
  if (in) {
    (void)!::read(ep0, &b, 0);
  } else {
    (void)!::write(ep0, &b, 0);
  }
}

void halt_out(int ep_fd) {
  uint8_t b = 0;
  (void)!::write(ep_fd, &b, 1);  // fails with EBADMSG once the halt is set
}

bool bulk_fault(Fault& f, uint64_t bytes, int out_fd, const char* tag, const std::string& detail) {
  if ((f.kind != Fault::unbind && f.kind != Fault::halt && f.kind != Fault::stop) || bytes < f.at) return false;
  const Fault::Kind kind = f.kind;
  f.kind = Fault::none;
  std::printf("%s-FAULT %s at %llu bulk bytes, %s\n", tag,
              kind == Fault::unbind ? "unbind" : kind == Fault::halt ? "halt" : "stop",
              static_cast<unsigned long long>(bytes), detail.c_str());
  std::fflush(stdout);
  if (kind == Fault::unbind) unbind_later(f.udc_file, tag);
  if (kind == Fault::halt) halt_out(out_fd);
  return kind == Fault::stop;
}

void unbind_later(const std::string& udc_file, const char* tag) {
  std::thread([f = udc_file, tag] {
    FILE* fp = std::fopen(f.c_str(), "w");
    if (!fp || std::fputs("\n", fp) < 0 || std::fclose(fp) != 0)
      std::printf("%s-ERROR cannot write %s: %s\n", tag, f.c_str(), std::strerror(errno));
  }).detach();
}

bool write_file(const std::string& path, const void* p, size_t n) {
  const std::string tmp = path + ".tmp";
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) return false;
  const bool ok = std::fwrite(p, 1, n, f) == n;
  return std::fclose(f) == 0 && ok && std::rename(tmp.c_str(), path.c_str()) == 0;
}

void note(const char* tag, const std::string& what) {
  std::printf("%s-EVENT %s\n", tag, what.c_str());
  std::fflush(stdout);
}

}  // namespace fixel::ffs
