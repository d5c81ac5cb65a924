#include "acquisition/scope/line_reader.h"

#include <cstring>

#include "core/util/error.h"

namespace spud::acq {
namespace {
constexpr std::size_t kChunk = 1 << 20;
constexpr std::size_t kMaxLine = std::size_t{64} << 20;
}

LineReader::LineReader(const std::filesystem::path& path) : name_(path.filename().string()) {
  file_ = std::fopen(path.string().c_str(), "rb");
  if (!file_) throw InputError(path.string(), "cannot open the file for reading");
  std::error_code ec;
  const auto sz = std::filesystem::file_size(path, ec);
  size_ = ec ? 0 : static_cast<std::size_t>(sz);
  buf_.resize(kChunk);
}

LineReader::LineReader(std::string_view text, std::string name)
    : name_(std::move(name)), mem_(text), memory_(true), size_(text.size()) {}

LineReader::~LineReader() {
  if (file_) std::fclose(file_);
}

// Moves the unread tail to the front of the buffer and appends a new chunk; grows the
// buffer when a single line is longer than it.
bool LineReader::refill() {
  if (eof_ || memory_) return false;
  if (pos_ > 0) {
    std::memmove(buf_.data(), buf_.data() + pos_, end_ - pos_);
    end_ -= pos_;
    pos_ = 0;
  }
  if (end_ == buf_.size()) {
    // One line fills the buffer: grow it, up to a limit no oscilloscope export comes near
    // (a binary file or a file without line ends would otherwise take all memory).
    if (buf_.size() >= kMaxLine)
      throw InputError(name_ + " line " + std::to_string(line_ + 1),
                       "line longer than " + std::to_string(kMaxLine >> 20) + " MiB; this is not a text export");
    buf_.resize(buf_.size() * 2);
  }
  const std::size_t got = std::fread(buf_.data() + end_, 1, buf_.size() - end_, file_);
  if (got == 0) {
    if (std::ferror(file_)) throw InputError(name_, "read error after " + std::to_string(consumed_) + " bytes");
    eof_ = true;
    return false;
  }
  end_ += got;
  return true;
}

bool LineReader::next(std::string_view& line) {
  const char* base = nullptr;
  std::size_t start = 0, nl = 0;
  if (memory_) {
    if (pos_ >= mem_.size()) return false;
    base = mem_.data();
    start = pos_;
    const void* p = std::memchr(base + pos_, '\n', mem_.size() - pos_);
    nl = p ? static_cast<std::size_t>(static_cast<const char*>(p) - base) : mem_.size();
    pos_ = p ? nl + 1 : nl;
  } else {
    for (;;) {
      const void* p = end_ > pos_ ? std::memchr(buf_.data() + pos_, '\n', end_ - pos_) : nullptr;
      if (p) {
        nl = static_cast<std::size_t>(static_cast<const char*>(p) - buf_.data());
        start = pos_;
        pos_ = nl + 1;
        break;
      }
      if (!refill()) {
        if (pos_ >= end_) return false;
        start = pos_;
        nl = end_;  // last line without a terminator
        pos_ = end_;
        break;
      }
    }
    base = buf_.data();
  }
  consumed_ += (pos_ - start);
  std::size_t len = nl - start;
  if (len > 0 && base[start + len - 1] == '\r') --len;
  line = std::string_view(base + start, len);
  if (!bomChecked_) {
    bomChecked_ = true;
    if (line.size() >= 3 && static_cast<unsigned char>(line[0]) == 0xEF &&
        static_cast<unsigned char>(line[1]) == 0xBB && static_cast<unsigned char>(line[2]) == 0xBF)
      line.remove_prefix(3);
  }
  ++line_;
  return true;
}

}  // namespace spud::acq
