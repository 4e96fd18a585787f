"""The verdict of :func:`uavplan.solvers.certificates.verify.verify`: what was checked, what was
not, and each failed claim."""

from __future__ import annotations

from dataclasses import dataclass, field

RESOLVE_HINT = "run with --resolve"
"""How to check what only a second search proves (the CLI's flag; ``resolve=True`` in Python)."""


@dataclass
class Verdict:
    """What :func:`verify` found.

    Attributes
    ----------
    failures
        Every checked claim that does not hold, one sentence each.
    checked
        What was checked, one line each: the instance, each point, then each claim of the
        answer (``"feasibility of every path: ..."``, ``"optimality (...): re-proved by milp,
        the same answer"``).
    unchecked
        Each claim that was not checked, as ``"<claim> (<what it says>): <why not>"``
        (``"optimality (the answer is complete and every point optimal): not re-proved (run
        with --resolve)"``): what a reader must not take as proved.
    notes
        What was seen but proves nothing against the certificate (a file whose bytes differ
        from the certified file's while its content is the same).
    """

    failures: list[str] = field(default_factory=list)
    checked: list[str] = field(default_factory=list)
    unchecked: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)

    @property
    def holds(self) -> bool:
        """Whether every checked claim holds (:attr:`unchecked` says what was not checked)."""
        return not self.failures

    @property
    def complete(self) -> bool:
        """Whether every claim was checked and holds."""
        return self.holds and not self.unchecked

    def summary(self) -> str:
        """For humans: what was checked and what was not, the notes, each failure, and a last
        line that says "every claim holds" only if every claim was checked."""
        lines = [f"checked: {c}" for c in self.checked]
        lines += [f"not checked: {u}" for u in self.unchecked]
        lines += [f"note: {n}" for n in self.notes]
        lines += [f"FAILED: {f}" for f in self.failures]
        count = len(self.failures)
        if not self.holds:
            verdict = f"{count} claim{'s' if count > 1 else ''} fail{'' if count > 1 else 's'}"
        elif self.unchecked:
            names = dict.fromkeys(u.split(":")[0].split(" (")[0] for u in self.unchecked)
            hint = f" ({RESOLVE_HINT})" if any(RESOLVE_HINT in u for u in self.unchecked) else ""
            verdict = f"every checked claim holds; not checked: {', '.join(names)}{hint}"
        else:
            verdict = "every claim holds"
        return "\n".join([*lines, f"certificate: {verdict}"])


__all__ = ["RESOLVE_HINT", "Verdict"]
