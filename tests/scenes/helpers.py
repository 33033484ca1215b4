"""Paths shared by the scene tests."""

from pathlib import Path

COURSE = Path(__file__).resolve().parents[1] / "data" / "course-scenes"
COURSE_FILES = sorted(COURSE.glob("*.xml"))
#: course files whose model paths leave their folder (relative build paths)
OUTSIDE = {"phase1_melpereira7_configuration.xml", "phase2_melpereira7_static_solar_system.xml"}
