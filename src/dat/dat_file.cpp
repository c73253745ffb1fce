// DatFile: mapping, header validation (docs/dat.md "Header checks") and record reads.
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "dat/dat_internal.hpp"

namespace aclight {

DatFile::Impl::~Impl() {
  if (map) munmap(map, map_len);
}

namespace {

Error header_error(const std::string& path, ErrorCode code, std::uint64_t offset,
                   const std::string& what) {
  return Error{code, path + ": header: " + what + " at byte offset " + std::to_string(offset)};
}

// Parses and validates the header of f (data/size already set).
Status parse_header(DatFile::Impl& f) {
  auto u32_at = [&](std::size_t off) { return detail::load_u32_le(f.data + off); };
  DatHeader& h = f.header;
  std::uint32_t base;
  if (f.size >= kDatHeaderOffset + 0x50 && u32_at(kDatHeaderOffset) == kDatMagic) {
    base = kDatHeaderOffset;
    h.pre_tod = false;
    h.magic = u32_at(base);
    h.block_size = static_cast<std::int32_t>(u32_at(base + 0x04));
    h.file_size = static_cast<std::int32_t>(u32_at(base + 0x08));
    h.data_set = u32_at(base + 0x0C);
    h.data_subset = u32_at(base + 0x10);
    h.first_free = static_cast<std::int32_t>(u32_at(base + 0x14));
    h.last_free = static_cast<std::int32_t>(u32_at(base + 0x18));
    h.free_count = static_cast<std::int32_t>(u32_at(base + 0x1C));
    h.root = static_cast<std::int32_t>(u32_at(base + 0x20));
    h.new_lru = static_cast<std::int32_t>(u32_at(base + 0x24));
    h.old_lru = static_cast<std::int32_t>(u32_at(base + 0x28));
    h.use_lru = u32_at(base + 0x2C);
    h.master_map_id = u32_at(base + 0x30);
    h.engine_version = u32_at(base + 0x34);
    h.game_version = u32_at(base + 0x38);
    std::memcpy(h.major_version, f.data + base + 0x3C, 16);
    h.minor_version = u32_at(base + 0x4C);
    f.data_start = base + 0x50;
    f.node_size = 62 * 4 + 4 + 61 * 24;
    f.entry_size = 24;
  } else if (f.size >= kDatHeaderOffsetPreTod + 44 && u32_at(kDatHeaderOffsetPreTod) == kDatMagic) {
    // docs/dat.md "Header checks": magic, block size, file size, iteration, free head, free tail,
    // free count, root, 3 unknown u32.
    base = kDatHeaderOffsetPreTod;
    h.pre_tod = true;
    h.magic = u32_at(base);
    h.block_size = static_cast<std::int32_t>(u32_at(base + 0x04));
    h.file_size = static_cast<std::int32_t>(u32_at(base + 0x08));
    h.iteration = u32_at(base + 0x0C);
    h.first_free = static_cast<std::int32_t>(u32_at(base + 0x10));
    h.last_free = static_cast<std::int32_t>(u32_at(base + 0x14));
    h.free_count = static_cast<std::int32_t>(u32_at(base + 0x18));
    h.root = static_cast<std::int32_t>(u32_at(base + 0x1C));
    f.data_start = base + 44;
    f.node_size = 62 * 4 + 4 + 61 * 12;
    f.entry_size = 12;
  } else if ((f.size < kDatHeaderOffset + 0x50 && f.size < kDatHeaderOffsetPreTod + 44) ||
             (f.size >= kDatHeaderOffset + 4 && f.size < kDatHeaderOffset + 0x50 &&
              u32_at(kDatHeaderOffset) == kDatMagic)) {
    return header_error(
        f.path, ErrorCode::kTruncated, f.size,
        "file of " + std::to_string(f.size) + " bytes is shorter than a dat header; it ends");
  } else {
    std::uint32_t got = f.size >= kDatHeaderOffset + 4 ? u32_at(kDatHeaderOffset) : 0;
    return header_error(f.path, ErrorCode::kBadMagic, kDatHeaderOffset,
                        "magic " + format_record_id(got) +
                            " is not 0x00005442 (\"BT\", also not at " +
                            "0x12C for the pre-ToD layout)");
  }
  if (h.block_size < kDatMinBlockSize || h.block_size > kDatMaxBlockSize) {
    return header_error(f.path, ErrorCode::kBadBlockSize, base + 4,
                        "block size " + std::to_string(h.block_size) + " is outside [" +
                            std::to_string(kDatMinBlockSize) + ", " +
                            std::to_string(kDatMaxBlockSize) + "]");
  }
  if (h.file_size < 0 || static_cast<std::uint64_t>(h.file_size) > f.size) {
    return header_error(f.path, ErrorCode::kBadFileSize, base + 8,
                        "header file size " + std::to_string(h.file_size) +
                            " is larger than the real size " + std::to_string(f.size) +
                            " (truncated file?)");
  }
  if (static_cast<std::uint32_t>(h.file_size) < f.data_start) {
    return header_error(
        f.path, ErrorCode::kBadFileSize, base + 8,
        "header file size " + std::to_string(h.file_size) + " is smaller than the header itself");
  }
  f.limit = static_cast<std::uint32_t>(h.file_size);
  f.payload = static_cast<std::uint32_t>(h.block_size) - 4;
  std::uint32_t root = static_cast<std::uint32_t>(h.root);
  if (root < f.data_start || static_cast<std::uint64_t>(root) + 4 > f.limit) {
    return header_error(f.path, ErrorCode::kOffsetOutOfRange, base + (h.pre_tod ? 0x1C : 0x20),
                        "root node offset " + format_record_id(root) +
                            " is outside the data area [" + std::to_string(f.data_start) + ", " +
                            std::to_string(f.limit) + ")");
  }
  return {};
}

}  // namespace

Result<DatFile> DatFile::open(const std::string& path) {
  auto impl = std::make_shared<Impl>();
  impl->path = path;
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Error{ErrorCode::kIo, path + ": cannot open: " + std::strerror(errno)};
  struct stat st {};
  if (fstat(fd, &st) != 0) {
    int e = errno;
    ::close(fd);
    return Error{ErrorCode::kIo, path + ": cannot stat: " + std::strerror(e)};
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    return Error{ErrorCode::kIo, path + ": not a regular file"};
  }
  impl->size = static_cast<std::size_t>(st.st_size);
  if (impl->size > 0x7FFFFFFFu) {
    // Offsets and the header's file size are i32 (docs/dat.md "Header checks"); the reader maps at
    // most 2 GiB.
    impl->size = 0x7FFFFFFFu;
  }
  if (impl->size > 0) {
    void* m = mmap(nullptr, impl->size, PROT_READ, MAP_PRIVATE, fd, 0);
    if (m == MAP_FAILED) {
      int e = errno;
      ::close(fd);
      return Error{ErrorCode::kIo, path + ": cannot map: " + std::strerror(e)};
    }
    impl->map = m;
    impl->map_len = impl->size;
    impl->data = static_cast<const std::uint8_t*>(m);
  }
  ::close(fd);
  ACLIGHT_TRY(parse_header(*impl));
  return DatFile(std::move(impl));
}

Result<DatFile> DatFile::open_memory(std::vector<std::uint8_t> bytes, std::string name) {
  auto impl = std::make_shared<Impl>();
  impl->path = std::move(name);
  impl->owned = std::move(bytes);
  impl->data = impl->owned.data();
  impl->size = std::min<std::size_t>(impl->owned.size(), 0x7FFFFFFFu);
  ACLIGHT_TRY(parse_header(*impl));
  return DatFile(std::move(impl));
}

const DatHeader& DatFile::header() const {
  return impl_->header;
}
const std::string& DatFile::path() const {
  return impl_->path;
}
std::size_t DatFile::size() const {
  return impl_->size;
}

Result<std::vector<std::uint8_t>> DatFile::read_stored(const DatEntry& entry) const {
  std::vector<std::uint8_t> out;
  // read_chain checks the size against the file before this allocation matters, but the
  // allocation happens first: check here too.
  const Impl& f = *impl_;
  if (entry.size > f.limit) {
    return dat::error(
        f, ErrorCode::kChainTooShort, entry.id, entry.offset,
        "record size " + std::to_string(entry.size) + " is larger than the file, first block");
  }
  out.resize(entry.size);
  ACLIGHT_TRY(dat::read_chain(f, entry.offset, entry.size, entry.id, "record", out.data()));
  return out;
}

Status DatFile::read_into(const DatEntry& entry, std::vector<std::uint8_t>& out) const {
  const Impl& f = *impl_;
  if (entry.size > f.limit) {
    return dat::error(
        f, ErrorCode::kChainTooShort, entry.id, entry.offset,
        "record size " + std::to_string(entry.size) + " is larger than the file, first block");
  }
  if (!entry.compressed()) {
    out.resize(entry.size);
    return dat::read_chain(f, entry.offset, entry.size, entry.id, "record", out.data());
  }
  std::vector<std::uint8_t> stored(entry.size);
  ACLIGHT_TRY(dat::read_chain(f, entry.offset, entry.size, entry.id, "record", stored.data()));
  return dat::inflate_record(f, entry, stored, out);
}

Result<std::vector<std::uint8_t>> DatFile::read(const DatEntry& entry) const {
  std::vector<std::uint8_t> out;
  ACLIGHT_TRY(read_into(entry, out));
  return out;
}

Result<std::vector<std::uint8_t>> DatFile::read(std::uint32_t id) const {
  ACLIGHT_TRY_ASSIGN(const DatEntry entry, find(id));
  return read(entry);
}

}  // namespace aclight
