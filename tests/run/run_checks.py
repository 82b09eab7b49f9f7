"""Shared by the run scripts' checks: our stderr lines and a failure list."""

failures = []


def ours(text):
    """Our stderr lines; Open MPI may add its own ("[host:pid] mca_sharedfp_...") when /tmp is busy."""
    return [l for l in text.strip().splitlines() if l.startswith("drum_kokkos")]


def expect(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)
