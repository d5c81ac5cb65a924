// Prints FFTW wisdom for the time-domain objective's transforms (core/dsp/fft.cpp,
// RealFftWorkspace: aligned, out of place, r2c and c2r) at the lengths the study's settings
// use: 8192 (4096 samples, zero-padded) and 16384 (8192 samples). The output replaces
// core/dsp/fft_wisdom.inc's string; FFTW_PATIENT takes ~10 s here. Wisdom names the
// codelets FFTW chose on the machine that made it; where those are missing (another CPU or
// FFTW build) the workspace falls back to its FFTW_ESTIMATE plans.
#include <fftw3.h>

#include <cstdio>
#include <initializer_list>

int main() {
  for (int n : {8192, 16384}) {
    double* in = fftw_alloc_real(static_cast<size_t>(n));
    fftw_complex* out = fftw_alloc_complex(static_cast<size_t>(n / 2 + 1));
    fftw_destroy_plan(fftw_plan_dft_r2c_1d(n, in, out, FFTW_PATIENT));
    fftw_destroy_plan(fftw_plan_dft_c2r_1d(n, out, in, FFTW_PATIENT));
    fftw_free(in);
    fftw_free(out);
  }
  char* w = fftw_export_wisdom_to_string();
  std::fputs(w, stdout);
  fftw_free(w);
  return 0;
}
