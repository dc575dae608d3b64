// How well one place's predicted occupancy explains the cells a frame
// observes there (the per-place score of localisation.h).
//
// Hamming (Krajník et al. §IV-A): the number of observed cells whose state
// differs from the thresholded prediction s'(t) = p(t) >= threshold. It
// treats a cell predicted at p = 0.51 like one predicted at 1, and its usual
// normalisation by the cells compared lets a place that knows a handful of
// the frame's cells score as well as one that explains all of them.
//
// Log-likelihood ratio: with the cells independent, the evidence that the
// frame was taken at the place, against a map that knows nothing
// (p = 1/2 for every cell),
//     L = Σ_c log( P(o_c | p_c(t)) / (1/2) ),
//     P(1 | p) = p, P(0 | p) = 1 - p, p clamped to [floor, 1 - floor].
// A confident correct prediction adds up to log(2 (1 - floor)) ≈ 0.64 nats,
// an uncertain one (p near 1/2) about nothing, a confident wrong one
// log(2 floor) ≈ -2.3 nats (floor 0.05); cells the place never observed
// contribute 0 (they are not compared). So the score rewards the places whose
// prediction at t is both right and sure, over as many of the frame's cells
// as they know, and discounts the cells their model is unsure about. The
// floor is the chance that a cell is observed against a perfect prediction
// (registration, cell quantisation): without it one such cell would veto
// the place.
#pragma once

#include <cstdint>
#include <span>

namespace evermap::temporal {

// Cells whose observed state (occupied[i] != 0) differs from p[i] >= threshold.
// The spans have equal length (asserted).
uint32_t HammingMismatches(std::span<const float> p, std::span<const uint8_t> occupied, double threshold);

// L above in nats; floor in (0, 1/2).
double LogLikelihoodRatio(std::span<const float> p, std::span<const uint8_t> occupied, double floor);

}  // namespace evermap::temporal
