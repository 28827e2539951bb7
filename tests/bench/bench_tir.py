"""Benchmark: reading, editing and writing `.tir` files (the GUI re-parses on every upload
and the writer runs on every download). Prints milliseconds per file against the target."""

from __future__ import annotations

from _timing import ROOT, TYRES, best_of

from models.tir import detect_model, read_tir

TARGET_MS = 5.0  # "a few ms" per typical file
SHARED = ROOT.parent / "shared" / "tyre-files" / "tir"
FILES = sorted(TYRES.glob("*.tir")) + sorted(
    p for p in SHARED.glob("*.tir") if "NOT_TNO" not in p.name
)


def per_call_ms(fn, repeat: int = 30) -> float:
    """Milliseconds per call: the best of three rounds of ``repeat`` calls."""
    rounds = best_of(lambda: [fn() for _ in range(repeat)], 3, warm_up=True)
    return rounds.wall / repeat * 1e3


def main() -> None:
    print(f"{'file':60s} {'read':>8s} {'edit+write':>11s}   target {TARGET_MS} ms")
    worst = 0.0
    for path in FILES:
        data = path.read_bytes()
        doc = read_tir(data)
        key = "LMUY" if doc.has("LMUY") else next(iter(doc.numeric_params()))
        read_ms = per_call_ms(lambda d=data: detect_model(read_tir(d)))
        edit_ms = per_call_ms(lambda d=doc, k=key: d.with_values({k: 0.9}).to_bytes())
        worst = max(worst, read_ms, edit_ms)
        print(f"{path.name[:60]:60s} {read_ms:7.2f}  {edit_ms:10.2f}")
    print(f"worst {worst:.2f} ms = {worst / TARGET_MS:.2f} x target")


if __name__ == "__main__":
    main()
