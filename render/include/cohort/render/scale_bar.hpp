#pragma once
/// The length of a picture's scale bar: a round number of metres for the view.

namespace cohort::render {

/// The largest length of the form 1, 2 or 5 x 10^k metres that is at most a fifth of
/// `view_width_m`; the next round length is at most 2.5 times larger, so the bar
/// always spans more than 2/25 and at most 1/5 of the view.
/// Precondition: `view_width_m` is finite and > 0; otherwise returns 1.
double scale_bar_length_m(double view_width_m);

}  // namespace cohort::render
