/*
 * plate_reading.h — what a zeroed force plate under the landing mat reads,
 * given the model's plate force (grf_vert_n: the mat's bottom springs on
 * the plate, less the resting mat's weight). One rule for every place that
 * predicts or synthesises a plate: the rig's PRED_GRF (host/rig/engine.c)
 * and the recorded-trial series (host/model/plate_record.c, which `landing
 * synth` writes and `landing diagnose` compares).
 *
 * The rule: never below zero. The rig zeroes the plate with the mat lying
 * on it; after the gymnast has left the mat, the mat lies on it again and
 * the plate reads its zero. The model instead lets its mat layers rebound
 * free of the plate (its bottom springs carry compression only): measured,
 * the handspring vault's grf_vert_n is −59.939 N, the resting weight of its
 * 6.1 kg of layers, from 70 ms to the end of the 100 ms window, and PRED_GRF
 * sat at −40 N / −60 N there (issue 15, "negative predictions"). While the
 * gymnast loads the mat the model's plate force is not negative, so the
 * rule changes nothing before the unloading.
 */
#ifndef LM_MODEL_PLATE_READING_H
#define LM_MODEL_PLATE_READING_H

double plate_reading_fz_n(double grf_zeroed_n);

#endif
