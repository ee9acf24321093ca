// A band-limited emission profile's value: sum_l a_l P_l(x) for l < count (at most 16), by the
// Legendre recurrence P_l = ((2l - 1) x P_(l-1) - (l - 1) P_(l-2)) / l. Shared by the G-buffer pass
// (an emitter pixel's radiance towards the camera) and the lighting pass's Monte Carlo estimator
// (the radiance along a sample direction). The loop runs to 16 with a straight-line body (the terms
// past count are multiplied by 0), as llvmpipe prefers.
#ifndef SHCLIP_RENDER_LEGENDRE_SERIES
#define SHCLIP_RENDER_LEGENDRE_SERIES

float legendre_series(float coefficients[16], int count, float x) {
  float previous = 1.0, current = x;
  float sum = count > 0 ? coefficients[0] : 0.0;
  for (int l = 1; l < 16; ++l) {
    if (l > 1) {
      float next = (float(2 * l - 1) * x * current - float(l - 1) * previous) / float(l);
      previous = current;
      current = next;
    }
    sum += l < count ? coefficients[l] * current : 0.0;
  }
  return sum;
}

#endif
