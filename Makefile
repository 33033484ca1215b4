# meshgen: `make demo` sets up and runs the main job into out/; `make test` sets up and runs the tests.
# Both bootstrap .venv from the lock file (uv.lock), install missing Debian packages with apt,
# and the npm tools locally from tools/package-lock.json.

PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
# uv installs the lock; it is itself pinned with hashes in tools/uv-requirements.txt
UV_HOME := .tools/uv
UV := $(UV_HOME)/bin/uv
# never let uv download a Python of its own: the machine's python3 is the one to use
export UV_PYTHON_DOWNLOADS := never
APT_PACKAGES := libegl1 libegl-mesa0 libgl1-mesa-dri libosmesa6 xvfb libglx-mesa0 xdotool chromium
# the other PyOpenGL release the platform detection is tested against (tests/exporters)
ALT := .tools/pyopengl-other

.PHONY: setup system venv uv node_tools blender demo test test-latest lock lint bench clean

setup: system venv

# Debian packages the preview renderer needs (headless EGL/OSMesa) and the viewer's tests
# (Xvfb with GLX, xdotool to send keys), and headless Chromium for the HTML report's
# interactive view (tests/validation/test_report_browser.py); installed only when missing.
system:
	@missing=""; for p in $(APT_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages:$$missing"; \
	  SUDO=""; [ "$$(id -u)" = 0 ] || SUDO=sudo; \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing >/dev/null; \
	fi

uv: $(UV)

$(UV): tools/uv-requirements.txt
	test -x $(UV_HOME)/bin/python || $(PYTHON) -m venv $(UV_HOME)
	$(UV_HOME)/bin/python -m pip install -q --disable-pip-version-check --require-hashes \
	  -r tools/uv-requirements.txt
	touch $@

# exactly the locked versions (runtime and test extras), meshgen itself installed editable
venv: $(VENV)/.installed

# then the bytecode of what meshgen imports is written once (even where the environment
# sets PYTHONDONTWRITEBYTECODE), so that no command compiles a thousand modules again
WARM := env -u PYTHONDONTWRITEBYTECODE
$(VENV)/.installed: $(UV) uv.lock pyproject.toml scripts/warm_bytecode.py
	UV_PROJECT_ENVIRONMENT=$(VENV) $(UV) sync --locked --extra test --python $(PYTHON) --quiet
	$(WARM) $(PY) scripts/warm_bytecode.py
	touch $@

# PyOpenGL 3.1.10 beside the locked 4.x, for the test that detects the bound platform
# under both (pure Python, so a --target folder is enough)
$(ALT)/.installed: $(UV) tools/pyopengl-other.txt
	$(UV) pip install --quiet --no-deps --require-hashes --python $(PYTHON) --target $(ALT) \
	  -r tools/pyopengl-other.txt
	touch $@

# refresh uv.lock to the newest releases that pyproject.toml's ranges admit, and the
# hashes of the pinned tools (edit the version in tools/*.in to move a tool)
COMPILE := $(UV) pip compile --quiet --generate-hashes --universal --python-version 3.10 --no-header
lock: $(UV)
	$(UV) lock --upgrade --python $(PYTHON)
	$(COMPILE) tools/uv-requirements.in -o tools/uv-requirements.txt
	$(COMPILE) tools/pyopengl-other.in -o tools/pyopengl-other.txt
	$(UV) pip compile --quiet --generate-hashes --universal --python-version 3.11 --no-header \
	  tools/blender.in -o tools/blender.txt

demo: setup
	$(VENV)/bin/meshgen --version
	bash scripts/demo.sh out

# npm tools the tests run (gltf-validator, three), installed locally under tools/ from the lock;
# node and npm come from Debian when missing.
node_tools: tools/node_modules/.installed

tools/node_modules/.installed: tools/package.json tools/package-lock.json
	@command -v node >/dev/null && command -v npm >/dev/null || { \
	  echo "installing Debian packages: nodejs npm"; \
	  SUDO=""; [ "$$(id -u)" = 0 ] || SUDO=sudo; \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq nodejs npm >/dev/null; }
	npm ci --prefix tools --no-audit --no-fund --loglevel=error
	touch $@

# Blender as a Python module (bpy, pinned with hashes in tools/blender.txt) in a venv of its
# own, for the tests that import meshgen's files into Blender. bpy 4.5's wheels are for
# CPython 3.11 only: uv takes the machine's 3.11 whatever python3 is (it never downloads one).
BLENDER := .tools/blender
blender: $(BLENDER)/.installed

$(BLENDER)/.installed: $(UV) tools/blender.txt
	$(UV) venv --quiet --allow-existing --python 3.11 $(BLENDER)
	$(UV) pip install --quiet --require-hashes --python $(BLENDER)/bin/python -r tools/blender.txt
	touch $@

lint: venv
	$(VENV)/bin/ruff check .

test: setup lint node_tools $(ALT)/.installed $(BLENDER)/.installed
	MESHGEN_PYOPENGL_OTHER=$(abspath $(ALT)) $(PY) -m pytest -q
	$(PY) -m benchmarks --smoke

# Tomorrow's releases: a second venv with the newest release of everything (the lock
# ignored), the whole suite run there, and the packages that differ from the lock.
# Not part of CI: someone else's release must not fail our CI, but it tells us first.
LATEST := .venv-latest
test-latest: system node_tools $(ALT)/.installed $(BLENDER)/.installed
	rm -rf $(LATEST)
	$(UV) venv --quiet --python $(PYTHON) $(LATEST)
	$(UV) pip install --quiet --python $(LATEST)/bin/python --upgrade --resolution highest -e '.[test]'
	$(WARM) $(LATEST)/bin/python scripts/warm_bytecode.py
	$(PY) scripts/lock_diff.py $(LATEST)/bin/python
	MESHGEN_PYOPENGL_OTHER=$(abspath $(ALT)) $(LATEST)/bin/python -m pytest -q

bench: setup
	$(PY) -m benchmarks

clean:
	rm -rf $(VENV) $(LATEST) .tools out build *.egg-info .pytest_cache .ruff_cache
