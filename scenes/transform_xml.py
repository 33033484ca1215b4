"""The transform elements of a scene (<translate>, <rotate>, <scale>, and their animated
forms with time=) read into Transforms, in either dialect.
"""

from __future__ import annotations

from meshgen.scenes._xml import Element
from meshgen.scenes.dialects import TABLES
from meshgen.scenes.transforms import (
    CatmullRomPath,
    Rotate,
    Scale,
    Spin,
    Transform,
    Translate,
)
from meshgen.scenes.values import FALSE, TRUE, Attributes, ElementReader

from meshgen.errors import MeshgenError

#: A period above this many seconds is implausible for a scene (the course states seconds;
#: a minute written in milliseconds is 60000).
LONG_TIME = 3600.0
#: A period more than this many times the median of the file's other periods is implausible.
FAR_ABOVE = 100.0


def _duration(seconds: float) -> str:
    """A long time in the unit a person would say it in: '16.7 hours', '2.5 days'."""
    for unit, size in (("years", 365.25 * 86400.0), ("days", 86400.0), ("hours", 3600.0),
                       ("minutes", 60.0)):
        if seconds >= size:
            return f"{seconds / size:.3g} {unit}"
    return f"{seconds:g} seconds"


class TransformReader(ElementReader):
    """Reads transform elements; `dialect` ("scene" or "world") picks the spellings."""

    dialect = "scene"

    def __init__(self, file: str) -> None:
        super().__init__(file)
        #: every animation period read so far: (element, value as written, seconds)
        self.periods: list[tuple[Element, str, float]] = []

    def transform(self, el: Element) -> Transform:
        """The Transform a <translate>, <rotate> or <scale> element stands for."""
        attrs = self.attributes(el, TABLES[self.dialect, el.tag])
        try:
            if el.tag == "translate":
                return self.translate(el, attrs)
            if el.tag == "rotate":
                return self.rotate(el, attrs)
            return Scale(self.vector(el, attrs, "", 1.0), source=self.source(el))
        except MeshgenError as exc:
            if exc.file is not None:
                raise
            raise self.error(el, exc.message) from None

    def time(self, el: Element, attrs: Attributes) -> float:
        """An animation's time= in seconds (> 0; remembered for `check_periods`)."""
        name, value = attrs["time"]
        seconds = self.number(el, name, value)
        if seconds <= 0:
            raise self.error(el, f"time={value!r}: an animation needs a time > 0 seconds")
        self.periods.append((el, value, seconds))
        return seconds

    def check_periods(self) -> None:
        """Warn once about each period that is implausible for the scene, saying how it was
        read: over an hour, or over FAR_ABOVE times the median of the file's other periods
        (a time written in milliseconds among times in seconds)."""
        import statistics

        for k, (el, value, seconds) in enumerate(self.periods):
            others = [p[2] for i, p in enumerate(self.periods) if i != k]
            median = statistics.median(others) if others else None
            if seconds > LONG_TIME:
                why = "over an hour"
            elif median is not None and seconds > FAR_ABOVE * median:
                why = (f"over {FAR_ABOVE:g} times the median of the file's other periods "
                       f"({median:g} s)")
            else:
                continue
            self.warn(
                el,
                f'time="{value.strip()}" is read as {seconds:.15g} seconds '
                f"({_duration(seconds)}), {why}; the course states seconds: if it is "
                f'milliseconds, write time="{seconds / 1000:.15g}"',
            )

    def translate(self, el: Element, attrs: Attributes) -> Transform:
        """A fixed Translate, or with time= a closed Catmull-Rom path through its <point>s."""
        points = [p for p in el.elements() if p.tag == "point"]
        for other in el.elements():
            if other.tag != "point":
                self.warn(other, f"unknown element <{other.tag}> in <translate> ignored")
        if "closed" in attrs and not self.boolean(el, *attrs["closed"]):
            self.warn(el, "closed=false is not supported: the path is read as a closed loop")
        if "time" not in attrs:
            if points:
                self.warn(el, "<point> children without time= are ignored")
            if "align" in attrs:
                self.warn(el, "align= without time= is ignored")
            return Translate(self.vector(el, attrs, "", 0.0), source=self.source(el))
        seconds = self.time(el, attrs)
        if any(k in attrs for k in ("x", "y", "z")):
            self.warn(el, "x/y/z on an animated translate are ignored (the path gives the place)")
        align = self.boolean(el, *attrs["align"]) if "align" in attrs else False
        if len(points) < 4:
            raise self.error(
                el, f"a Catmull-Rom path needs at least 4 <point>s, got {len(points)}"
            )
        coords = []
        for p in points:
            pattrs = self.attributes(p, TABLES[self.dialect, "point"])
            coords.append(self.vector(p, pattrs, "", 0.0))
        return CatmullRomPath(coords, seconds, align, source=self.source(el))

    def rotate(self, el: Element, attrs: Attributes) -> Transform:
        """A fixed Rotate by angle= degrees, or with time= a Spin (a turn every time s)."""
        axis = self.vector(el, attrs, "axis", 0.0)
        if not any(axis):
            raise self.error(el, "the rotation axis is zero; give axisX/axisY/axisZ (x/y/z)")
        if "clockwise" in attrs:
            name, value = attrs["clockwise"]
            text = value.strip().lower()
            if text in ("cw", "clockwise", *TRUE):
                axis = (-axis[0], -axis[1], -axis[2])
            elif text not in ("ccw", "counterclockwise", "counter-clockwise", *FALSE):
                raise self.error(el, f"{name}={value!r} is not CW or CCW")
        if "time" in attrs:
            if "angle" in attrs:
                self.warn(el, "angle= is ignored when time= is present")
            return Spin(self.time(el, attrs), axis, source=self.source(el))
        return Rotate(self.get(el, attrs, "angle", 0.0), axis, source=self.source(el))
