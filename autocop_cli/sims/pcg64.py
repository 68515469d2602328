"""numpy's ``default_rng(seed).random()`` numbers, the first of them computed without numpy.

Importing numpy costs about 0.2 s, more than a short command does otherwise (``autocop run
--decisions 1``). Every random number autocop uses is a double from
``numpy.random.default_rng(seed)``, and the sequence is fixed by numpy's documented algorithms:

* ``SeedSequence(seed)`` mixes the seed's 32-bit words into a pool of four words and hashes
  the pool into the generator's 128-bit state and increment (numpy/random/bit_generator.pyx);
* ``PCG64`` steps a 128-bit linear congruential state and outputs its XSL-RR permutation
  (O'Neill's ``pcg_setseq_128_xsl_rr_64``);
* ``Generator.random()`` keeps the top 53 bits of each 64-bit output, times 2**-53.

``Numbers(seed).draw(n)`` computes them in Python while the budget of this process lasts, then
hands its exact state to a numpy ``PCG64`` and lets numpy continue: the numbers are the same
either way (``tests/test_agent.py`` compares them with numpy's over many seeds, lengths and
switch points). Python is several times slower than numpy per stream, so it is used only for
the first ``PURE_BUDGET`` numbers of a process, and not at all once numpy is imported.
"""

from __future__ import annotations

import os
import sys
from typing import Any

PURE_BUDGET = 4096  # numbers per process computed in Python (a few ms) before numpy takes over

_MASK32 = 0xFFFFFFFF
_MASK64 = (1 << 64) - 1
_MASK128 = (1 << 128) - 1
_MULTIPLIER = 0x2360ED051FC65DA44385DF649FCCF645  # PCG's default 128-bit multiplier
_DOUBLE_UNIT = 1.0 / (1 << 53)
# SeedSequence's hash constants (numpy/random/bit_generator.pyx)
_INIT_A, _MULT_A = 0x43B0D7E5, 0x931E8875
_INIT_B, _MULT_B = 0x8B51F9DD, 0x58F38DED
_MIX_MULT_L, _MIX_MULT_R = 0xCA01F9DD, 0x4973F715
_POOL_SIZE = 4
_XSHIFT = 16

_pure_left = PURE_BUDGET


class Numbers:
    """The doubles of ``numpy.random.default_rng(seed)``, drawn ``n`` at a time as a list.

    Pickles where it stands, as numpy's generator would, and without numpy when numpy has not
    taken over yet (a checkpoint of a short run).
    """

    __slots__ = ("_state", "_increment", "_numpy")

    def __init__(self, seed: int | list[int] | None, in_python: bool | None = None) -> None:
        """``in_python``: whether the first numbers are computed in Python; by default, while
        numpy is not imported (once it is, it is faster)."""
        if in_python is None:
            in_python = "numpy" not in sys.modules
        words = _seed_words(seed) if in_python else None
        if words is None:  # numpy's own, or a seed only numpy understands
            self._numpy: Any = _import_numpy().random.default_rng(seed)
        else:
            self._state, self._increment = _pcg64_seed(words)
            self._numpy = None

    def draw(self, n: int) -> list[float]:
        global _pure_left
        if self._numpy is None:
            if n <= _pure_left:
                _pure_left -= n
                return self._pure_draw(n)
            self._numpy = _numpy_pcg64(self._state, self._increment)
        return self._numpy.random(n).tolist()

    def _pure_draw(self, n: int) -> list[float]:
        state, increment = self._state, self._increment
        numbers = []
        for _ in range(n):
            state = (state * _MULTIPLIER + increment) & _MASK128
            high = state >> 64
            folded = (high ^ state) & _MASK64
            rotation = high >> 58
            output = ((folded >> rotation) | (folded << (64 - rotation))) & _MASK64
            numbers.append((output >> 11) * _DOUBLE_UNIT)
        self._state = state
        return numbers

    def __reduce__(self) -> tuple:
        if self._numpy is not None:
            return (_from_numpy, (self._numpy,))
        return (_from_state, (self._state, self._increment))


def _from_state(state: int, increment: int) -> Numbers:
    numbers = Numbers.__new__(Numbers)
    numbers._state, numbers._increment, numbers._numpy = state, increment, None
    return numbers


def _from_numpy(generator: Any) -> Numbers:
    numbers = Numbers.__new__(Numbers)
    numbers._numpy = generator
    return numbers


def _numpy_pcg64(state: int, increment: int) -> Any:
    """A numpy generator that continues exactly where the Python one stands."""
    numpy = _import_numpy()
    bit_generator = numpy.random.PCG64()
    bit_generator.state = {
        "bit_generator": "PCG64", "state": {"state": state, "inc": increment},
        "has_uint32": 0, "uinteger": 0,
    }  # fmt: skip
    return numpy.random.Generator(bit_generator)


def _import_numpy() -> Any:
    """numpy and numpy.random, imported with Ctrl-C held back until they are (``interrupts``):
    the import happens inside a command's loop, once the Python budget is spent, where a lost
    Ctrl-C let the command go on as if it had not been pressed."""
    if "numpy.random" in sys.modules:
        return sys.modules["numpy"]
    from autocop_cli import interrupts

    with interrupts.held():
        import numpy
        import numpy.random
    return numpy


def _uint32_words(value: int) -> list[int]:
    """SeedSequence's reading of a non-negative int: its 32-bit words, least significant first."""
    words = []
    while True:
        words.append(value & _MASK32)
        value >>= 32
        if not value:
            return words


def _seed_words(seed: Any) -> list[int] | None:
    """The entropy words SeedSequence(seed) mixes; None for a seed this module leaves to numpy
    (numpy's integer types, negative numbers, anything numpy rejects with its own message)."""
    if seed is None:  # fresh entropy, as much as SeedSequence(None) draws (os.urandom, as
        # secrets.randbits does, without importing the secrets module)
        return _uint32_words(int.from_bytes(os.urandom(_POOL_SIZE * 4), "little"))
    if type(seed) is int:
        return _uint32_words(seed) if seed >= 0 else None
    if type(seed) is list and seed and all(type(part) is int and part >= 0 for part in seed):
        return [word for part in seed for word in _uint32_words(part)]
    return None


def _pcg64_seed(words: list[int]) -> tuple[int, int]:
    """(state, increment) of ``PCG64(SeedSequence(entropy))``, the entropy given as its words."""
    hash_const = _INIT_A

    def hashmix(value: int) -> int:
        nonlocal hash_const
        value ^= hash_const
        hash_const = (hash_const * _MULT_A) & _MASK32
        value = (value * hash_const) & _MASK32
        return value ^ (value >> _XSHIFT)

    def mix(x: int, y: int) -> int:
        result = (_MIX_MULT_L * x - _MIX_MULT_R * y) & _MASK32
        return result ^ (result >> _XSHIFT)

    pool = [hashmix(words[i] if i < len(words) else 0) for i in range(_POOL_SIZE)]
    for source in range(_POOL_SIZE):
        for target in range(_POOL_SIZE):
            if source != target:
                pool[target] = mix(pool[target], hashmix(pool[source]))
    for source in range(_POOL_SIZE, len(words)):
        for target in range(_POOL_SIZE):
            pool[target] = mix(pool[target], hashmix(words[source]))

    # generate_state(4, uint64): eight 32-bit words, paired little-endian
    hash_const = _INIT_B
    state_words = []
    for i in range(8):
        value = pool[i % _POOL_SIZE] ^ hash_const
        hash_const = (hash_const * _MULT_B) & _MASK32
        value = (value * hash_const) & _MASK32
        state_words.append(value ^ (value >> _XSHIFT))
    initial_state, sequence = (
        (state_words[i] | state_words[i + 1] << 32) << 64 | state_words[i + 2] | state_words[i + 3] << 32
        for i in (0, 4)
    )
    # pcg_setseq_128_srandom_r: the increment is odd; step from 0, add the seed, step again
    increment = (sequence << 1 | 1) & _MASK128
    state = (increment + initial_state) & _MASK128
    state = (state * _MULTIPLIER + increment) & _MASK128
    return state, increment
