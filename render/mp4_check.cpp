#include "render/mp4_check.hpp"

#include <array>
#include <fstream>
#include <optional>
#include <vector>

namespace testbed::render {

namespace {

struct Box {
  std::string type;
  std::uint64_t body = 0;  // offset of the body in the file
  std::uint64_t end = 0;   // offset just past the box
};

std::uint64_t big_endian(const unsigned char* p, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = v << 8 | p[i];
  return v;
}

class Mp4Reader {
 public:
  explicit Mp4Reader(const std::filesystem::path& file) : in_(file, std::ios::binary) {
    std::error_code ec;
    size_ = std::filesystem::file_size(file, ec);
    if (ec) size_ = 0;
  }
  bool open() const { return static_cast<bool>(in_); }
  std::uint64_t size() const { return size_; }

  // The boxes in [begin, end), or a description of the first that does not fit.
  std::variant<std::vector<Box>, std::string> boxes(std::uint64_t begin, std::uint64_t end) {
    std::vector<Box> out;
    std::uint64_t at = begin;
    while (at < end) {
      if (end - at < 8) return "a torn box header at byte " + std::to_string(at);
      std::array<unsigned char, 16> h{};
      if (!read(at, h.data(), 8)) return "cannot read byte " + std::to_string(at);
      std::uint64_t size = big_endian(h.data(), 4);
      std::uint64_t header = 8;
      if (size == 1) {  // a 64-bit size follows the type
        if (end - at < 16 || !read(at + 8, h.data() + 8, 8))
          return "a torn box header at byte " + std::to_string(at);
        size = big_endian(h.data() + 8, 8);
        header = 16;
      } else if (size == 0) {  // the box runs to the end of its parent
        size = end - at;
      }
      const std::string type(reinterpret_cast<const char*>(h.data() + 4), 4);
      if (size < header || size > end - at)
        return "box '" + type + "' at byte " + std::to_string(at) + " runs past the end (" +
               std::to_string(size) + " bytes, " + std::to_string(end - at) + " left)";
      out.push_back({type, at + header, at + size});
      at += size;
    }
    return out;
  }

  bool read(std::uint64_t at, unsigned char* dest, std::size_t n) {
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(at));
    in_.read(reinterpret_cast<char*>(dest), static_cast<std::streamsize>(n));
    return static_cast<std::size_t>(in_.gcount()) == n;
  }

 private:
  std::ifstream in_;
  std::uint64_t size_ = 0;
};

std::optional<Box> find(const std::vector<Box>& boxes, const char* type) {
  for (const Box& b : boxes)
    if (b.type == type) return b;
  return std::nullopt;
}

}  // namespace

std::variant<std::uint64_t, std::string> mp4_sample_count(const std::filesystem::path& file) {
  Mp4Reader mp4(file);
  if (!mp4.open()) return std::string("cannot be read");
  if (mp4.size() == 0) return std::string("is empty");
  auto top = mp4.boxes(0, mp4.size());
  if (auto* why = std::get_if<std::string>(&top)) return *why;
  const auto& boxes = std::get<std::vector<Box>>(top);
  for (const char* needed : {"ftyp", "mdat", "moov"})
    if (!find(boxes, needed)) return std::string("has no '") + needed + "' box";
  // Down moov/trak/mdia/minf/stbl to the sample-size table.
  Box at = *find(boxes, "moov");
  for (const char* type : {"trak", "mdia", "minf", "stbl", "stsz"}) {
    auto children = mp4.boxes(at.body, at.end);
    if (auto* why = std::get_if<std::string>(&children)) return *why;
    const auto next = find(std::get<std::vector<Box>>(children), type);
    if (!next) return std::string("has no '") + type + "' box in its track";
    at = *next;
  }
  // stsz: version and flags (4 bytes), a common sample size (4), the sample count (4).
  std::array<unsigned char, 12> stsz{};
  if (at.end - at.body < stsz.size() || !mp4.read(at.body, stsz.data(), stsz.size()))
    return std::string("has a torn 'stsz' box");
  return big_endian(stsz.data() + 8, 4);
}

}  // namespace testbed::render
