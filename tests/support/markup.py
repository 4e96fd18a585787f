"""Names that are markup: an instance and zones named so, and every string of a JSON document.

A figure or a page must show each of these names as the characters it holds: a link that goes
nowhere, a script that never runs, an image never made, a template field never filled.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import uavplan
from uavplan.model import Instance

LINK = '<a href="https://example.invalid/x">x</a>'
SCRIPT = "<script>alert(1)</script>"
IMAGE = "<img src=x onerror=\"document.title='owned'\">"
TEMPLATE = "%{meta} {x} &amp; 100% 'q' \"qq\""
CLOSER = "</script><!-- -->"

PAYLOADS = (LINK, SCRIPT, IMAGE, TEMPLATE, CLOSER)
"""One of each kind of markup: plotly's link, HTML's script and event handler, plotly's
template field and a character reference, and what ends a ``<script>`` in HTML."""

ZONES = (
    uavplan.Sphere(54866, 54809, 8552, 1500, name=LINK),
    uavplan.Cylinder(67858, 55271, 800, name=SCRIPT),
    uavplan.Box(20000, 20000, 0, 21000, 21000, 900, name=IMAGE),
    uavplan.Sphere(90000, 10000, 5000, 700, name=TEMPLATE + CLOSER),
)
"""Zones away from data set 1's A and B, each named with markup."""

NAME = f"{LINK} {SCRIPT} {IMAGE} {TEMPLATE} {CLOSER}"
"""The instance's name: every payload at once."""


def hostile(instance: Instance) -> Instance:
    """``instance`` named :data:`NAME`, with the :data:`ZONES`."""
    named = Instance(
        instance.ids, instance.coords, instance.kinds, instance.unreliable, instance.params, NAME
    )
    return named.with_zones(list(ZONES))


def strings(doc: Any, where: str = "") -> Iterator[tuple[str, str]]:
    """Every string in a JSON document (keys too), with where it is (``data.3.name``)."""
    if isinstance(doc, str):
        yield where, doc
    elif isinstance(doc, dict):
        for key, value in doc.items():
            yield f"{where}.{key}!key", str(key)
            yield from strings(value, f"{where}.{key}")
    elif isinstance(doc, list):
        for i, value in enumerate(doc):
            yield from strings(value, f"{where}.{i}")
