/*
 * rng.h — counter-based uniform random numbers for the optimisers.
 * Internal.
 *
 * u(seed, index, stream) is a pure function: number `stream` of trial
 * `index`. A stream-based generator would tie each number to how many
 * were drawn before it, so a speculatively generated and then discarded
 * trial would shift every later number; with a counter, trial k draws the
 * same numbers however the work was batched. The mixer is SplitMix64's
 * finaliser (Steele, Lea & Flood 2014), applied twice so that nearby
 * seeds and indices give unrelated values.
 */
#ifndef LM_OPT_RNG_H
#define LM_OPT_RNG_H

static unsigned long long opt_rng_mix(unsigned long long z)
{
    z += 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

/* uniform on [0, 1), 53 random bits */
static double opt_rng_uniform(unsigned long long seed, unsigned long long index, unsigned stream)
{
    unsigned long long h = opt_rng_mix(seed ^ opt_rng_mix(index * 8u + stream));
    return (double)(h >> 11) * (1.0 / 9007199254740992.0);
}

#endif
