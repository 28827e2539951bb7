"""Fuzzing the reader: random mutations of real files raise nothing but TyreFileError, and
whatever loads still writes back byte-identical and survives an edit."""

from __future__ import annotations

import math

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from models.errors import TyreFileError
from models.tir import detect_model, read_tir
from tests.conftest import MANUAL_TYRE, shared_tir_files

NEGATIVE = "jcmadsen_NOT_TNO_matlab_style_235_60R16.tir"
SOURCES = [MANUAL_TYRE.read_bytes()] + [
    p.read_bytes() for p in shared_tir_files() if p.name != NEGATIVE
]

# Fragments that reach the reader's corners: brackets, quotes, comments, exponents,
# unit names, tables, line endings, NUL and non-ASCII bytes.
FRAGMENTS = [
    b"[", b"]", b"[UNITS]", b"[ SHAPE ]", b"{", b"}", b"{pen fz}", b"=", b"'", b'"', b"$",
    b"!", b"%", b"\\$", b"\t", b" ", b"\r", b"\n", b"\r\n", b"1e999", b"-1e-999", b"1.75e+005",
    b"1D3", b".", b"-", b"nan", b"inf", b"0", b"LENGTH = 'mm'\n", b"ANGLE='degree'\n",
    b"FORCE = 'lbf'\n", b"MASS = kg\n", b"LENGTH = 'furlong'\n", b"FITITYP = 21\n",
    b"USE_MODE = 24\n", b"PCY2 = 1\n", b"\x00", b"\xff", b"\xc3\xa9", b"\xef\xbb\xbf",
    b"9" * 400, b"KEY =", b"= 1", b"1.0 0.0\n", b"1,2;3\n",
]

mutation = st.one_of(
    st.tuples(st.just("insert"), st.integers(0, 10**6), st.sampled_from(FRAGMENTS)),
    st.tuples(st.just("delete"), st.integers(0, 10**6), st.integers(1, 40)),
    st.tuples(st.just("bytes"), st.integers(0, 10**6), st.binary(min_size=1, max_size=8)),
    st.tuples(st.just("dup_line"), st.integers(0, 10**6), st.integers(1, 3)),
    st.tuples(st.just("drop_line"), st.integers(0, 10**6), st.integers(1, 3)),
    st.tuples(st.just("truncate"), st.integers(0, 10**6), st.just(0)),
)


def mutate(data: bytes, ops: list[tuple]) -> bytes:
    for op, where, arg in ops:
        at = where % (len(data) + 1)
        if op == "insert" or op == "bytes":
            data = data[:at] + arg + data[at:]
        elif op == "delete":
            data = data[:at] + data[at + arg:]
        elif op == "truncate":
            data = data[:at]
        else:
            lines = data.split(b"\n")
            i = where % len(lines)
            if op == "dup_line":
                lines[i:i] = lines[i:i + 1] * arg
            else:
                del lines[i:i + arg]
            data = b"\n".join(lines)
    return data


def exercise(data: bytes) -> None:
    try:
        doc = read_tir(data, name="fuzz.tir")
    except TyreFileError as err:
        assert str(err).startswith("fuzz.tir")
        return
    assert doc.to_bytes() == data
    assert doc.text().encode(doc._encoding) == data
    detect_model(doc)
    doc.tables()
    params = doc.numeric_params()
    for w in doc.warnings:
        str(w)
    key = next(iter(params), None)
    if key is None:
        return
    value = 0.5 if not math.isfinite(params[key]) else params[key] * 0.5 + 0.25
    try:
        edited = doc.with_values({key: value})
    except TyreFileError:
        return  # e.g. the mutated file's key is text-typed in the schema
    again = read_tir(edited.to_bytes(), name="fuzz.tir")
    # the edited value reads back exactly (the writer's text, re-read with the file's units)
    assert again.value(key) == value, (key, again.value(key), value)


FUZZ = settings(max_examples=150, deadline=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])


@FUZZ
@given(source=st.sampled_from(SOURCES), ops=st.lists(mutation, min_size=1, max_size=6))
def test_mutated_real_files(source, ops):
    exercise(mutate(source, ops))


@FUZZ
@given(source=st.sampled_from(SOURCES), start=st.integers(0, 10**6),
       length=st.integers(1, 3000))
def test_slices_of_real_files(source, start, length):
    start %= len(source)
    exercise(source[start:start + length])


@FUZZ
@given(st.lists(st.sampled_from(FRAGMENTS), max_size=30))
def test_fragment_soup(parts):
    exercise(b"".join(parts))
