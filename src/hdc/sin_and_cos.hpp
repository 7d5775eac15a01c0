#pragma once

// The sine and the cosine of a packet of floats from one range reduction, for the encoder's
// phasors. Eigen 3.4's psin and pcos each reduce the argument to [-pi/4, pi/4] and evaluate both
// of their polynomials, then keep one of the two; computing both that way reduces twice and
// evaluates four polynomials. Here the reduction and the two polynomials are shared and both
// results kept. The arithmetic is Eigen's operation for operation (its constants, its order), so
// each result is bit for bit Eigen's sin or cos, and no HDC result changes; a kernel test holds the
// baseline path to Eigen's own functions. Only for kernels_isa.cpp, compiled once per path.

#include <Eigen/Core>

namespace hdrl {
namespace {

template <typename Packet>
struct SinesAndCosines {
  Packet sines;
  Packet cosines;
};

// Below this |x|, neither of Eigen's functions takes its slow reduction for huge arguments (from
// 18838 on without FMA, 71476 with it); at or above it, in any lane, the packet goes to them.
constexpr float kSharedReductionBelow = 16384.0f;

template <typename Packet>
SinesAndCosines<Packet> sin_and_cos(const Packet& x) {
  namespace ei = Eigen::internal;
  using IntegerPacket = typename ei::unpacket_traits<Packet>::integer_packet;

  const Packet magnitude = ei::pabs(x);
  if (ei::predux_any(ei::pcmp_le(ei::pset1<Packet>(kSharedReductionBelow), magnitude))) {
    return {ei::psin(x), ei::pcos(x)};
  }

  // The quadrant q, the nearest integer to |x| 2/pi: added to 2^23, it is the sum's low bits.
  const Packet rounding = ei::pset1<Packet>(12582912.0f);
  Packet shifted =
      ei::padd(ei::pmul(magnitude, ei::pset1<Packet>(0.636619746685028076171875f)), rounding);
  EIGEN_OPTIMIZATION_BARRIER(shifted)
  const IntegerPacket quadrant = ei::preinterpret<IntegerPacket>(shifted);
  const Packet q = ei::psub(shifted, rounding);

  // r = |x| - q pi/2, with pi/2 split into parts that together hold more bits than one float.
  Packet r = magnitude;
#if defined(EIGEN_HAS_SINGLE_INSTRUCTION_MADD)
  r = ei::pmadd(q, ei::pset1<Packet>(-1.57079601287841796875f), r);
  r = ei::pmadd(q, ei::pset1<Packet>(-3.1391647326017846353352069854736328125e-07f), r);
  r = ei::pmadd(
      q, ei::pset1<Packet>(-5.390302529957764765544681040410068817436695098876953125e-15f), r);
#else
  r = ei::pmadd(q, ei::pset1<Packet>(-1.5703125f), r);
  EIGEN_OPTIMIZATION_BARRIER(r)
  r = ei::pmadd(q, ei::pset1<Packet>(-0.000483989715576171875f), r);
  EIGEN_OPTIMIZATION_BARRIER(r)
  r = ei::pmadd(q, ei::pset1<Packet>(1.62865035235881805419921875e-07f), r);
  r = ei::pmadd(q, ei::pset1<Packet>(5.5644315544167710640977020375430583953857421875e-11f), r);
#endif

  const Packet r2 = ei::pmul(r, r);
  Packet cos_r = ei::pset1<Packet>(2.4372266125283204019069671630859375e-05f);
  cos_r = ei::pmadd(cos_r, r2, ei::pset1<Packet>(-0.00138865201734006404876708984375f));
  cos_r = ei::pmadd(cos_r, r2, ei::pset1<Packet>(0.041666619479656219482421875f));
  cos_r = ei::pmadd(cos_r, r2, ei::pset1<Packet>(-0.5f));
  cos_r = ei::pmadd(cos_r, r2, ei::pset1<Packet>(1.0f));
  Packet sin_r =
      ei::pset1<Packet>(-0.0001959234114083702898469196984621021329076029360294342041015625f);
  sin_r = ei::pmadd(
      sin_r, r2,
      ei::pset1<Packet>(0.0083326873655616851693794799871284340042620897293090820312500000f));
  sin_r = ei::pmadd(
      sin_r, r2,
      ei::pset1<Packet>(-0.1666666203982298255503735617821803316473960876464843750000000000f));
  sin_r = ei::pmadd(ei::pmul(sin_r, r2), r, r);

  // In an even quadrant sin x = +-sin r and cos x = +-cos r; in an odd one the two swap. The signs:
  // sin's is bit 1 of q, flipped for a negative x; cos's is bit 1 of q + 1.
  const IntegerPacket one = ei::pset1<IntegerPacket>(1);
  const Packet even =
      ei::preinterpret<Packet>(ei::pcmp_eq(ei::pand(quadrant, one), ei::pzero(quadrant)));
  const Packet sign_bit = ei::pset1frombits<Packet>(0x80000000u);
  const Packet sin_sign = ei::pand(
      ei::pxor(x, ei::preinterpret<Packet>(ei::plogical_shift_left<30>(quadrant))), sign_bit);
  const Packet cos_sign = ei::pand(
      ei::preinterpret<Packet>(ei::plogical_shift_left<30>(ei::padd(quadrant, one))), sign_bit);
  return {ei::pxor(ei::pselect(even, sin_r, cos_r), sin_sign),
          ei::pxor(ei::pselect(even, cos_r, sin_r), cos_sign)};
}

}  // namespace
}  // namespace hdrl
