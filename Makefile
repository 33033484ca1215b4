# meshgen: `make demo` sets up and runs the main job into out/; `make test` sets up and runs the tests.
# Both bootstrap .venv, install missing Debian packages with apt, and npm tools locally.

PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
PIP := $(PY) -m pip
APT_PACKAGES := libegl1 libegl-mesa0 libgl1-mesa-dri libosmesa6 xvfb libglx-mesa0 xdotool
PYRENDER := pyrender==0.1.45

.PHONY: setup system venv node_tools demo test lint bench clean

setup: system venv

# Debian packages the preview renderer needs (headless EGL/OSMesa) and the viewer's tests
# (Xvfb with GLX, xdotool to send keys); installed only when missing.
system:
	@missing=""; for p in $(APT_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages:$$missing"; \
	  SUDO=""; [ "$$(id -u)" = 0 ] || SUDO=sudo; \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing >/dev/null; \
	fi

venv: $(VENV)/.installed

$(VENV)/.installed: pyproject.toml Makefile
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PIP) install -q --upgrade pip
	$(PIP) install -q -e '.[test,bench]' --config-settings editable_mode=compat
	$(PIP) install -q --no-deps $(PYRENDER)
	touch $@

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

lint: venv
	$(VENV)/bin/ruff check .

test: setup lint node_tools
	$(PY) -m pytest -q

bench: setup
	$(PY) -m benchmarks

clean:
	rm -rf $(VENV) out build *.egg-info .pytest_cache .ruff_cache
