#!/usr/bin/env bash
# The size of an exported C policy, the latency of one hdrl_policy_act() and the return it earns,
# for the README: ALGO trained with its defaults (and CONFIG, if given) on CartPole-long for
# EPISODES episodes (seed 0), exported as float and as int8, each compiled with cc -O2, timed
# over many calls on fixed observations, and loaded back as a shared library by
# `hdrl eval --policy-library` for 100 CartPole-long episodes (evaluation seed 100).
# Usage: scripts/export_size_and_latency.sh HDRL_BINARY [ALGO [EPISODES [CONFIG]]]
set -euo pipefail
hdrl=$1
algo=${2:-bqhd}
episodes=${3:-400}
config=${4:+--config "$4"}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# shellcheck disable=SC2086  # config is two words or none
"$hdrl" train --algo "$algo" --env CartPole-long --episodes "$episodes" --seed 0 $config --out "$work/run" > /dev/null
cat > "$work/time_act.c" <<'C'
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "hdrl_policy.h"

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int by_value(const void *a, const void *b) {
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* The median over 21 batches of 1000 calls, on observations that change every call. */
int main(void) {
  float observation[HDRL_POLICY_OBSERVATION_SIZE] = {0};
  double batches[21];
  int batch, call, i, sum = 0;
  for (batch = 0; batch < 21; ++batch) {
    const double start = now();
    for (call = 0; call < 1000; ++call) {
      for (i = 0; i < HDRL_POLICY_OBSERVATION_SIZE; ++i) observation[i] = 0.001f * (float)((call * 7 + i * 13) % 200 - 100);
      sum += hdrl_policy_act(observation);
    }
    batches[batch] = (now() - start) / 1000.0;
  }
  qsort(batches, 21, sizeof batches[0], by_value);
  printf("%.1f us per act (median of 21 batches of 1000; actions summed: %d)\n", 1e6 * batches[10], sum);
  return 0;
}
C
for precision in f32 int8; do
  "$hdrl" export --checkpoint "$work/run" --precision "$precision" --out "$work/$precision" > /dev/null
  cc -std=c99 -O2 -Wall -Werror -I"$work/$precision" -c "$work/$precision/hdrl_policy.c" -o "$work/$precision/hdrl_policy.o"
  cc -std=c99 -O2 -Wall -Werror -I"$work/$precision" "$work/time_act.c" "$work/$precision/hdrl_policy.o" -lm -o "$work/$precision/time_act"
  cc -std=c99 -O2 -Wall -Werror -shared -fPIC "$work/$precision/hdrl_policy.c" -lm -o "$work/$precision/policy.so"
  source_bytes=$(cat "$work/$precision/hdrl_policy.c" "$work/$precision/hdrl_policy.h" | wc -c)
  object_bytes=$(size -B "$work/$precision/hdrl_policy.o" | awk 'NR == 2 {print $1 + $2 + $3}')
  mean_return=$("$hdrl" eval --policy-library "$work/$precision/policy.so" --env CartPole-long --episodes 100 --seed 100 --out "$work/eval-$precision" | sed -n 's/^return: mean \([^,]*\),.*/\1/p')
  echo "$algo $precision: source $source_bytes bytes, compiled $object_bytes bytes (text + data + bss); $("$work/$precision/time_act"); mean return over 100 CartPole-long episodes $mean_return"
done
