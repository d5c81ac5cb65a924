// libFuzzer target: the WAV reader (acquisition/excitation: libsndfile through readWav)
// and the read-back report that `spudlab-cli wavinfo` and the GUI show.
#include <cmath>
#include <cstdint>

#include "acquisition/excitation/wav_file.h"
#include "acquisition/excitation/wav_report.h"
#include "core/util/error.h"
#include "tests/fuzz/fuzz_support.h"

int spud::fuzz::runWav(const std::uint8_t* data, std::size_t size) {
  using spud::fuzz::check;
  const auto path = spud::fuzz::writeInput("fuzz.wav", data, size);
  try {
    const spud::acq::WavData d = spud::acq::readWav(path);
    check(d.samples.rows() == d.frames && d.samples.cols() == d.channels, "samples are frames x channels");
  } catch (const spud::Error&) {
    return 0;
  }
  try {
    const spud::acq::WavReport r = spud::acq::analyzeWav(path);
    check(r.channel.size() == static_cast<std::size_t>(r.channels), "one report per channel");
  } catch (const spud::Error&) {
  }
  return 0;
}

#ifdef SPUDLAB_FUZZ_ENTRY
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return spud::fuzz::runWav(data, size);
}
#endif
