"""Procedural textures for the demo scenes: bands, value noise and craters, made with NumPy.

Run `python -m meshgen.scenes.demos.textures` to write them into scenes/demos/textures/ (they are
committed; a test checks that this code still makes exactly them). Every image is seeded,
so the output is the same on every run. Sphere textures are equirectangular (u = longitude,
v = latitude, v up) and wrap seamlessly in u.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from pathlib import Path

import numpy as np
from PIL import Image

FOLDER = Path(__file__).with_name("textures")

#: Colours in a texture are reduced to a palette this large: the PNGs stay a few KB.
PALETTE_COLOURS = 96

Palette = list[tuple[float, tuple[int, int, int]]]


# -- building blocks ---------------------------------------------------------------------
def _coords(height: int, width: int) -> tuple[np.ndarray, np.ndarray]:
    """(u, v) pixel-centre coordinates in [0, 1], v = 1 on the top row, as (H, W) arrays."""
    u = (np.arange(width) + 0.5) / width
    v = 1.0 - (np.arange(height) + 0.5) / height
    return np.broadcast_to(u, (height, width)), np.broadcast_to(v[:, None], (height, width))


def value_noise(
    height: int, width: int, cells: tuple[int, int], rng: np.random.Generator
) -> np.ndarray:
    """Smooth random values in [0, 1] on a grid of cells (rows, cols), periodic across u."""
    rows, cols = cells
    grid = rng.random((rows + 1, cols))
    gy = (np.arange(height) + 0.5) / height * rows
    gx = (np.arange(width) + 0.5) / width * cols
    y0 = np.minimum(np.floor(gy).astype(int), rows - 1)
    x0 = np.floor(gx).astype(int) % cols
    ty, tx = gy - y0, gx - np.floor(gx)
    ty, tx = ty * ty * (3 - 2 * ty), tx * tx * (3 - 2 * tx)  # smoothstep
    x1 = (x0 + 1) % cols
    top = grid[np.ix_(y0, x0)] * (1 - tx) + grid[np.ix_(y0, x1)] * tx
    bottom = grid[np.ix_(y0 + 1, x0)] * (1 - tx) + grid[np.ix_(y0 + 1, x1)] * tx
    return top * (1 - ty[:, None]) + bottom * ty[:, None]


def fractal(
    height: int, width: int, base: tuple[int, int], octaves: int, rng: np.random.Generator,
    gain: float = 0.5,
) -> np.ndarray:
    """Octaves of value noise (each twice as fine, `gain` times as strong), scaled to [0, 1]."""
    total = np.zeros((height, width))
    amplitude, weight = 1.0, 0.0
    rows, cols = base
    for _ in range(octaves):
        total += amplitude * value_noise(height, width, (rows, cols), rng)
        weight += amplitude
        amplitude *= gain
        rows, cols = rows * 2, cols * 2
    total /= weight
    low, high = total.min(), total.max()
    return (total - low) / (high - low) if high > low else total


def palette(values: np.ndarray, stops: Palette) -> np.ndarray:
    """(H, W, 3) float colours 0..255 by piecewise-linear interpolation between stops."""
    positions = [p for p, _ in stops]
    channels = [np.interp(values, positions, [c[i] for _, c in stops]) for i in range(3)]
    return np.stack(channels, axis=-1)


def craters(
    image: np.ndarray, count: int, radius: tuple[float, float], rng: np.random.Generator,
    depth: float = 0.35,
) -> np.ndarray:
    """Darken round craters with a bright rim into an equirectangular image (in place)."""
    height, width = image.shape[:2]
    u, v = _coords(height, width)
    lon, lat = u * 2 * np.pi, (v - 0.5) * np.pi
    for _ in range(count):
        clon = rng.random() * 2 * np.pi
        clat = np.arcsin(rng.random() * 1.8 - 0.9)
        r = rng.uniform(*radius)
        # great-circle distance from the crater centre
        cos_d = np.sin(lat) * np.sin(clat) + np.cos(lat) * np.cos(clat) * np.cos(lon - clon)
        d = np.arccos(np.clip(cos_d, -1, 1)) / r
        shade = np.where(d < 1, 1 - depth * (1 - d**2), 1.0)
        rim = np.exp(-(((d - 1.0) / 0.18) ** 2)) * depth * 0.6
        image *= (shade + rim)[..., None]
    return image


def _bands(height: int, width: int, rng: np.random.Generator, count: float, wobble: float,
           stops: Palette) -> np.ndarray:
    """Latitude bands (a gas giant), their edges wobbled by noise."""
    u, v = _coords(height, width)
    turbulence = fractal(height, width, (4, 8), 4, rng) - 0.5
    lat = v + wobble * turbulence
    stripes = 0.5 + 0.5 * np.sin(lat * np.pi * count + 2.0 * fractal(height, width, (2, 3), 2, rng))
    return palette(stripes * 0.85 + 0.15 * fractal(height, width, (8, 16), 3, rng), stops)


def _finish(rgb: np.ndarray) -> Image.Image:
    """The float image as a small palette PNG image."""
    image = Image.fromarray(np.clip(np.rint(rgb), 0, 255).astype(np.uint8), "RGB")
    return image.quantize(PALETTE_COLOURS, method=Image.Quantize.MEDIANCUT,
                          dither=Image.Dither.NONE)


def _polar_caps(rgb: np.ndarray, start: float, colour: tuple[int, int, int],
                rng: np.random.Generator) -> np.ndarray:
    height, width = rgb.shape[:2]
    _, v = _coords(height, width)
    edge = start + 0.05 * (fractal(height, width, (2, 8), 3, rng) - 0.5)
    cap = np.clip((np.abs(v - 0.5) * 2 - edge) / 0.03, 0, 1)[..., None]
    return rgb * (1 - cap) + np.array(colour) * cap


# -- the bodies of the solar system --------------------------------------------------------
W, H = 256, 128


def sun() -> Image.Image:
    """Orange-yellow granulation."""
    rng = np.random.default_rng(1)
    granules = fractal(H, W, (8, 16), 5, rng, gain=0.6)
    return _finish(palette(granules, [(0, (200, 60, 0)), (0.5, (255, 150, 20)),
                                      (0.8, (255, 210, 80)), (1, (255, 245, 190))]))


def mercury() -> Image.Image:
    """Grey, heavily cratered."""
    rng = np.random.default_rng(2)
    rgb = palette(fractal(H, W, (4, 8), 5, rng), [(0, (90, 85, 80)), (1, (180, 170, 160))])
    return _finish(craters(rgb, 60, (0.03, 0.12), rng))


def venus() -> Image.Image:
    """Yellowish cloud swirls."""
    rng = np.random.default_rng(3)
    u, v = _coords(H, W)
    swirl = fractal(H, W, (3, 6), 4, rng)
    value = 0.5 + 0.5 * np.sin(v * np.pi * 6 + swirl * 6)
    return _finish(palette(0.6 * value + 0.4 * swirl, [(0, (170, 120, 50)),
                                                         (0.6, (225, 190, 120)),
                                                         (1, (250, 235, 190))]))


def earth() -> Image.Image:
    """Oceans, continents, ice caps and clouds."""
    rng = np.random.default_rng(4)
    height = fractal(H, W, (4, 8), 6, rng)
    ocean = palette(height, [(0, (10, 30, 90)), (0.55, (30, 80, 160)), (1, (60, 120, 190))])
    land = palette(fractal(H, W, (6, 12), 4, rng), [(0, (40, 110, 40)), (0.6, (120, 140, 60)),
                                                     (1, (160, 130, 90))])
    is_land = np.clip((height - 0.55) / 0.02, 0, 1)[..., None]
    rgb = ocean * (1 - is_land) + land * is_land
    rgb = _polar_caps(rgb, 0.82, (240, 245, 250), rng)
    clouds = np.clip((fractal(H, W, (4, 10), 5, rng) - 0.55) / 0.3, 0, 0.85)[..., None]
    return _finish(rgb * (1 - clouds) + 255 * clouds)


def moon() -> Image.Image:
    """Grey highlands, dark maria and craters."""
    rng = np.random.default_rng(5)
    maria = fractal(H, W, (3, 6), 4, rng)
    rgb = palette(maria, [(0, (70, 70, 72)), (0.45, (110, 110, 112)), (0.55, (160, 160, 158)),
                          (1, (200, 200, 195))])
    return _finish(craters(rgb, 70, (0.02, 0.1), rng))


def mars() -> Image.Image:
    """Rust-red with craters and polar caps."""
    rng = np.random.default_rng(6)
    rgb = palette(fractal(H, W, (4, 8), 5, rng), [(0, (90, 35, 20)), (0.45, (170, 80, 40)),
                                                  (0.7, (200, 110, 60)), (1, (220, 150, 100))])
    rgb = craters(rgb, 25, (0.02, 0.08), rng, depth=0.2)
    return _finish(_polar_caps(rgb, 0.86, (235, 230, 225), rng))


def _rocky(seed: int, dark: tuple[int, int, int], light: tuple[int, int, int],
           count: int, size: tuple[int, int] = (W, H)) -> Image.Image:
    rng = np.random.default_rng(seed)
    width, height = size
    rgb = palette(fractal(height, width, (4, 8), 5, rng), [(0, dark), (1, light)])
    return _finish(craters(rgb, count, (0.05, 0.2), rng))


def phobos() -> Image.Image:
    """Dark cratered rock."""
    return _rocky(7, (60, 50, 45), (140, 120, 105), 20, (128, 64))


def deimos() -> Image.Image:
    """Lighter cratered rock."""
    return _rocky(8, (80, 70, 60), (170, 150, 130), 14, (128, 64))


def jupiter() -> Image.Image:
    """Banded, with the Great Red Spot."""
    rng = np.random.default_rng(9)
    rgb = _bands(H, W, rng, 14, 0.05, [(0, (150, 100, 70)), (0.35, (200, 160, 120)),
                                       (0.65, (235, 220, 200)), (1, (245, 235, 220))])
    u, v = _coords(H, W)
    # the Great Red Spot, about 22 degrees south
    spot = ((u - 0.62) / 0.07) ** 2 + ((v - 0.38) / 0.055) ** 2
    red = 0.9 * np.clip((1.0 - spot) * 3, 0, 1)[..., None]
    return _finish(rgb * (1 - red) + np.array([190, 80, 50]) * red)


def io() -> Image.Image:
    """Sulphur yellow with dark volcanic spots."""
    rng = np.random.default_rng(10)
    rgb = palette(fractal(H, W, (4, 8), 5, rng), [(0, (200, 170, 40)), (0.5, (230, 210, 90)),
                                                  (1, (250, 240, 170))])
    spots = np.clip((fractal(H, W, (8, 16), 3, rng) - 0.7) / 0.08, 0, 1)[..., None]
    return _finish(rgb * (1 - spots) + np.array([90, 40, 20]) * spots)


def europa() -> Image.Image:
    """Pale ice crossed by brown cracks."""
    rng = np.random.default_rng(11)
    rgb = palette(fractal(H, W, (4, 8), 4, rng), [(0, (200, 190, 170)), (1, (245, 240, 230))])
    lines = np.abs(np.sin(fractal(H, W, (3, 6), 4, rng) * 40))
    crack = 0.8 * np.clip((0.15 - lines) / 0.1, 0, 1)[..., None]
    return _finish(rgb * (1 - crack) + np.array([140, 80, 50]) * crack)


def ganymede() -> Image.Image:
    """Grey-brown cratered ice."""
    return _rocky(12, (90, 85, 75), (185, 175, 160), 40)


def callisto() -> Image.Image:
    """Dark, densely cratered."""
    return _rocky(13, (45, 40, 35), (120, 105, 90), 80)


def saturn() -> Image.Image:
    """Pale yellow bands."""
    rng = np.random.default_rng(14)
    return _finish(_bands(H, W, rng, 10, 0.02, [(0, (180, 150, 100)), (0.5, (220, 195, 145)),
                                                (1, (240, 225, 185))]))


def titan() -> Image.Image:
    """Orange haze."""
    rng = np.random.default_rng(15)
    return _finish(_bands(H, W, rng, 4, 0.05, [(0, (170, 110, 40)), (1, (225, 170, 80))]))


def uranus() -> Image.Image:
    """Pale cyan, faint bands."""
    rng = np.random.default_rng(16)
    return _finish(_bands(H, W, rng, 6, 0.02, [(0, (150, 210, 220)), (1, (195, 235, 240))]))


def neptune() -> Image.Image:
    """Deep blue bands with a dark spot."""
    rng = np.random.default_rng(17)
    rgb = _bands(H, W, rng, 8, 0.04, [(0, (30, 60, 170)), (0.6, (60, 100, 210)),
                                      (1, (110, 150, 230))])
    u, v = _coords(H, W)
    spot = ((u - 0.3) / 0.05) ** 2 + ((v - 0.35) / 0.035) ** 2
    dark = np.clip(1.2 - spot, 0, 1)[..., None]
    return _finish(rgb * (1 - dark) + np.array([20, 30, 90]) * dark)


def saturn_ring() -> Image.Image:
    """Ring bands across v: on the flattened torus the radius is R + r cos(2 pi v)."""
    rng = np.random.default_rng(18)
    height, width = 256, 8
    _, v = _coords(height, width)
    radius = 0.5 + 0.5 * np.cos(2 * np.pi * v)  # 0 at the inner edge, 1 at the outer
    fine = value_noise(height, width, (64, 1), rng)
    value = 0.3 + 0.6 * fine * np.clip(1.5 - np.abs(radius - 0.45) * 2, 0, 1)
    cassini = np.exp(-(((radius - 0.72) / 0.035) ** 2))
    value = value * (1 - 0.9 * cassini)
    return _finish(palette(value, [(0, (40, 35, 30)), (0.5, (170, 150, 120)),
                                   (1, (235, 220, 190))]))


def rhea() -> Image.Image:
    """Bright cratered ice."""
    return _rocky(23, (150, 150, 155), (225, 225, 230), 45)


def triton() -> Image.Image:
    """Pinkish ice with a large polar cap."""
    rng = np.random.default_rng(24)
    rgb = palette(fractal(H, W, (4, 8), 5, rng), [(0, (170, 140, 130)), (0.5, (220, 200, 190)),
                                                  (1, (245, 235, 230))])
    return _finish(_polar_caps(rgb, 0.5, (250, 215, 200), rng))


def asteroid() -> Image.Image:
    """Small dark cratered rock."""
    return _rocky(19, (50, 45, 40), (140, 125, 110), 10, (64, 32))


def comet() -> Image.Image:
    """Icy blue-white."""
    rng = np.random.default_rng(20)
    return _finish(palette(fractal(128, 128, (4, 4), 5, rng),
                           [(0, (120, 150, 180)), (0.6, (200, 220, 240)), (1, (250, 252, 255))]))


# -- the sky behind the pictures -----------------------------------------------------------
SKY_W, SKY_H = 960, 540
#: star colours by temperature, blue-white hot to orange cool (blackbody colours, rounded)
STAR_COLOURS = np.array([(170, 191, 255), (202, 215, 255), (248, 247, 255),
                         (255, 244, 234), (255, 210, 161), (255, 204, 111)], dtype=float)


def starfield() -> Image.Image:
    """The night sky behind the solar system's pictures (`meshgen render --sky`): a faint
    blue-violet haze of value noise and 1800 stars, most faint, a few bright with a small
    glow (brightness follows a power law, as star counts by magnitude do)."""
    rng = np.random.default_rng(31)
    haze = fractal(SKY_H, SKY_W, (3, 5), 5, rng, gain=0.55) ** 2.2
    rgb = haze[..., None] * np.array([16.0, 14.0, 34.0]) + np.array([3.0, 3.0, 8.0])
    count = 1800
    ys, xs = rng.integers(0, SKY_H, count), rng.integers(0, SKY_W, count)
    brightness = np.clip(0.18 + 0.82 * rng.random(count) ** 5, 0.0, 1.0)
    colours = STAR_COLOURS[rng.integers(0, len(STAR_COLOURS), count)]
    for y, x, b, colour in zip(ys, xs, brightness, colours):
        rgb[y, x] = np.maximum(rgb[y, x], colour * b)
        if b > 0.55:  # a bright star: its four neighbours glow
            for dy, dx in ((0, 1), (0, -1), (1, 0), (-1, 0)):
                yy, xx = (y + dy) % SKY_H, (x + dx) % SKY_W
                rgb[yy, xx] = np.maximum(rgb[yy, xx], colour * b * 0.45)
    return _finish(rgb)


# -- the seed's single-object demos --------------------------------------------------------
def checker() -> Image.Image:
    """An 8x8 board tinted by u (red) and v (green), so the mapping's orientation shows."""
    u, v = _coords(128, 128)
    board = (np.floor(u * 8) + np.floor(v * 8)) % 2
    base = np.stack([u * 200 + 40, v * 200 + 40, np.full_like(u, 90)], axis=-1)
    return _finish(base * (0.45 + 0.55 * board[..., None]))


def donut() -> Image.Image:
    """Pink icing with sprinkles on half of the tube (v in 0.5..1: the torus's -Y half, which
    faces +Z once the demo turns it -90 degrees about X), dough on the other half."""
    rng = np.random.default_rng(21)
    u, v = _coords(128, 256)
    edge = 0.5 + 0.04 * (fractal(128, 256, (2, 12), 3, rng) - 0.5)
    top = ((v > edge) & (v < 0.98))[..., None]
    dough = palette(fractal(128, 256, (4, 8), 3, rng), [(0, (180, 120, 60)), (1, (220, 170, 100))])
    icing = np.broadcast_to(np.array([240, 130, 170], float), dough.shape).copy()
    sprinkle = value_noise(128, 256, (32, 64), rng)
    colours = np.array([[255, 255, 255], [80, 180, 240], [250, 220, 60], [120, 220, 120]], float)
    pick = (value_noise(128, 256, (32, 64), rng) * 3.999).astype(int)
    dots = (sprinkle > 0.82)[..., None]
    icing = np.where(dots, colours[pick], icing)
    return _finish(np.where(top, icing, dough))


def cone_stripes() -> Image.Image:
    """A traffic cone: orange with two white bands across v (height)."""
    u, v = _coords(128, 128)
    white = ((v > 0.3) & (v < 0.42)) | ((v > 0.6) & (v < 0.72))
    rgb = np.where(white[..., None], np.array([245, 245, 245]), np.array([240, 100, 20]))
    return _finish(rgb * (0.9 + 0.1 * np.cos(u * 2 * np.pi))[..., None])


def dice() -> Image.Image:
    """A die in the box's 3x2 atlas (meshgen.shapes.ATLAS): opposite faces sum to 7."""
    cell = 64
    image = np.full((2 * cell, 3 * cell, 3), 245.0)
    pips = {
        1: [(0.5, 0.5)],
        2: [(0.25, 0.25), (0.75, 0.75)],
        3: [(0.25, 0.25), (0.5, 0.5), (0.75, 0.75)],
        4: [(0.25, 0.25), (0.25, 0.75), (0.75, 0.25), (0.75, 0.75)],
        5: [(0.25, 0.25), (0.25, 0.75), (0.75, 0.25), (0.75, 0.75), (0.5, 0.5)],
        6: [(0.25, 0.25), (0.25, 0.5), (0.25, 0.75), (0.75, 0.25), (0.75, 0.5), (0.75, 0.75)],
    }
    faces = {"+Z": 1, "-Z": 6, "+X": 2, "-X": 5, "+Y": 3, "-Y": 4}
    from meshgen.shapes import ATLAS

    yy, xx = np.mgrid[0:cell, 0:cell]
    fx, fy = (xx + 0.5) / cell, (yy + 0.5) / cell
    for face, count in faces.items():
        col, row = ATLAS[face]
        top = (1 - row) * cell  # atlas rows count from the bottom (v up); images from the top
        tile = image[top:top + cell, col * cell:(col + 1) * cell]
        border = np.minimum.reduce([fx, fy, 1 - fx, 1 - fy]) < 0.04
        tile[border] = (170, 170, 170)
        for px, py in pips[count]:
            tile[(fx - px) ** 2 + (fy - py) ** 2 < 0.011] = (200, 30, 30) if count == 1 else (20,
                                                                                            20, 20)
    return _finish(image)


def porcelain() -> Image.Image:
    """White porcelain with a blue willow-like band pattern (each teapot patch maps 0..1)."""
    rng = np.random.default_rng(22)
    u, v = _coords(128, 128)
    pattern = 0.5 + 0.5 * np.sin(u * np.pi * 8) * np.sin(v * np.pi * 8)
    swirl = fractal(128, 128, (4, 4), 3, rng)
    blue = np.clip((pattern * 0.7 + swirl * 0.3 - 0.55) / 0.1, 0, 1)[..., None]
    return _finish(np.array([245, 245, 250]) * (1 - blue) + np.array([40, 70, 160]) * blue)


#: file name -> function making the image
TEXTURES: dict[str, Callable[[], Image.Image]] = {
    "sun.png": sun,
    "mercury.png": mercury,
    "venus.png": venus,
    "earth.png": earth,
    "moon.png": moon,
    "mars.png": mars,
    "phobos.png": phobos,
    "deimos.png": deimos,
    "jupiter.png": jupiter,
    "io.png": io,
    "europa.png": europa,
    "ganymede.png": ganymede,
    "callisto.png": callisto,
    "saturn.png": saturn,
    "titan.png": titan,
    "uranus.png": uranus,
    "neptune.png": neptune,
    "rhea.png": rhea,
    "triton.png": triton,
    "saturn_ring.png": saturn_ring,
    "asteroid.png": asteroid,
    "comet.png": comet,
    "starfield.png": starfield,
    "checker.png": checker,
    "donut.png": donut,
    "cone_stripes.png": cone_stripes,
    "dice.png": dice,
    "porcelain.png": porcelain,
}


def write_all(folder: Path = FOLDER) -> list[Path]:
    """Write every texture as PNG into `folder`; returns the paths written."""
    from meshgen.fileio import atomic_output

    folder.mkdir(parents=True, exist_ok=True)
    written = []
    for name, make in TEXTURES.items():
        target = folder / name
        with atomic_output(target, "wb") as handle:
            make().save(handle, format="PNG", optimize=True)
        written.append(target)
    return written


if __name__ == "__main__":
    for path in write_all(Path(sys.argv[1]) if len(sys.argv) > 1 else FOLDER):
        print(path)
