#pragma once
// Streaming line reader for oscilloscope exports: reads the file in 1 MiB chunks so that
// memory stays at the size of the samples, not of the text. Handles LF and CRLF (and a
// last line without a terminator) and skips a UTF-8 byte-order mark. A line longer than
// 64 MiB is refused (spud::InputError naming the line) instead of growing without bound.
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

namespace spud::acq {

class LineReader {
 public:
  // Opens `path`; throws spud::InputError naming it when it cannot be read.
  explicit LineReader(const std::filesystem::path& path);
  // Reads from memory (tests, the writer's round trips); `text` must outlive the reader.
  LineReader(std::string_view text, std::string name);
  ~LineReader();
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  // Next line without its terminator; false at end of input. The view is valid until the
  // next call.
  bool next(std::string_view& line);
  // 1-based number of the line last returned.
  std::size_t lineNumber() const { return line_; }
  // Total size of the input in bytes (for reserving sample storage).
  std::size_t sizeBytes() const { return size_; }
  // Bytes consumed so far.
  std::size_t bytesConsumed() const { return consumed_; }
  const std::string& name() const { return name_; }

 private:
  bool refill();

  std::FILE* file_ = nullptr;
  std::string name_;
  std::string buf_;
  std::string_view mem_;
  std::size_t pos_ = 0, end_ = 0;  // valid bytes in buf_ are [pos_, end_)
  bool eof_ = false, memory_ = false, bomChecked_ = false;
  std::size_t line_ = 0, size_ = 0, consumed_ = 0;
};

}  // namespace spud::acq
