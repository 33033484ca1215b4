// Load a .glb with three.js's GLTFLoader in Node and report what it sees, as JSON:
// node names, animation clips and their durations, textures found, the world position
// of named nodes at given times (AnimationMixer.setTime + updateMatrixWorld) and, with
// --vertices, the world-space vertex positions of every mesh (one per glTF primitive) then.
// usage: node three_probe.mjs FILE.glb [--at T1,T2,...] [--nodes NAME1,NAME2,...] [--vertices]
//        [--draco]
// --draco: decode KHR_draco_mesh_compression with three's DRACOLoader and the decoder three
// ships (examples/jsm/libs/draco/gltf), and report each mesh's vertex and index counts.
// Images are not decoded (Node has no DOM image loader): a loader plugin hands each texture
// back as a THREE.Texture that records the embedded image's bytes, after checking them.
import fs from "node:fs";
import { resolveObjectURL } from "node:buffer";
import { createRequire } from "node:module";
import path from "node:path";
import * as THREE from "three";
import { DRACOLoader } from "three/addons/loaders/DRACOLoader.js";
import { GLTFLoader } from "three/addons/loaders/GLTFLoader.js";

function option(name, fallback) {
  const i = process.argv.indexOf(name);
  return i > 0 ? process.argv[i + 1] : fallback;
}

const MAGIC = { "image/png": [0x89, 0x50, 0x4e, 0x47], "image/jpeg": [0xff, 0xd8, 0xff] };

class StubTextures {
  constructor(parser) {
    this.parser = parser;
    this.name = "meshgen_stub_textures";
  }
  async loadTexture(index) {
    const json = this.parser.json;
    const image = json.images[json.textures[index].source];
    if (image.bufferView === undefined) throw new Error(`texture ${index}: image is not embedded`);
    const bytes = new Uint8Array(await this.parser.getDependency("bufferView", image.bufferView));
    const magic = MAGIC[image.mimeType];
    if (!magic || !magic.every((b, k) => bytes[k] === b)) {
      throw new Error(`texture ${index}: bytes do not start like ${image.mimeType}`);
    }
    const texture = new THREE.Texture();
    texture.name = image.name || `image${json.textures[index].source}`;
    texture.userData = { mimeType: image.mimeType, byteLength: bytes.length };
    return texture;
  }
}

// DRACOLoader runs its decoder in a Web Worker made from a blob: URL and fetches the decoder
// files; Node has neither, so the worker's own source runs in this process (messages are
// copied and passed asynchronously, as a worker's are) and the files are read from three.
class InProcessWorker {
  constructor(url) {
    this.onmessage = null;
    this.ready = resolveObjectURL(url).text().then((body) => {
      // a worker's global scope: the typed array constructors and postMessage
      const self = Object.create(globalThis);
      self.postMessage = (data) => {
        const copy = structuredClone(data);
        setImmediate(() => this.onmessage({ data: copy }));
      };
      // no `process`: the Emscripten decoder must not take itself for a Node module
      return new Function("self", "process", `let onmessage;\n${body}\nreturn onmessage;`)(
        self, undefined);
    });
  }
  postMessage(data) {
    const copy = structuredClone(data);
    this.ready.then((handler) => handler({ data: copy }));
  }
  terminate() {}
}

function dracoLoader() {
  globalThis.Worker = InProcessWorker;
  const folder = path.join(path.dirname(createRequire(import.meta.url).resolve("three")),
    "..", "examples", "jsm", "libs", "draco", "gltf");
  const loader = new DRACOLoader();
  loader.setDecoderPath(folder + "/");
  loader._loadLibrary = (url, type) => {
    const bytes = fs.readFileSync(url);
    return Promise.resolve(type === "text" ? bytes.toString("utf8")
      : bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength));
  };
  return loader;
}

const file = process.argv[2];
const draco = process.argv.includes("--draco");
const times = option("--at", "").split(",").filter(Boolean).map(Number);
const wanted = option("--nodes", "").split(",").filter(Boolean);
const data = fs.readFileSync(file);
const buffer = data.buffer.slice(data.byteOffset, data.byteOffset + data.byteLength);
const loader = new GLTFLoader();
loader.register((parser) => new StubTextures(parser));
const decoder = draco ? dracoLoader() : null;
if (decoder) loader.setDRACOLoader(decoder);
const gltf = await loader.parseAsync(buffer, "");
if (decoder) decoder.dispose();
const scene = gltf.scene;

const names = [];
const meshes = [];
const geometry = {};
const textures = new Set();
const lights = [];
scene.traverse((object) => {
  names.push(object.name);
  if (object.isMesh) {
    meshes.push(object.name);
    const g = object.geometry;
    geometry[object.name] = {
      vertices: g.attributes.position.count,
      indices: g.index ? g.index.count : null,
      attributes: Object.keys(g.attributes).sort(),
      first: Array.from(g.attributes.position.array.slice(0, 3)),
    };
    const map = object.material && object.material.map;
    if (map) textures.add(JSON.stringify([map.name, map.userData.byteLength]));
  }
  if (object.isLight) lights.push({ type: object.type, name: object.name });
});

const report = {
  names,
  meshes,
  geometry,
  lights,
  textures: [...textures].map((t) => JSON.parse(t)),
  cameras: gltf.cameras.map((c) => ({ fov: c.fov, near: c.near, far: c.far, aspect: c.aspect })),
  clips: gltf.animations.map((clip) => ({ name: clip.name, duration: clip.duration, tracks: clip.tracks.length })),
  positions: {},
};

const mixer = new THREE.AnimationMixer(scene);
for (const clip of gltf.animations) mixer.clipAction(clip).play();
for (const t of times) {
  mixer.setTime(t);
  scene.updateMatrixWorld(true);
  const at = {};
  for (const name of wanted) {
    const object = scene.getObjectByName(name);
    if (!object) throw new Error(`no node named ${name}`);
    const p = new THREE.Vector3();
    object.getWorldPosition(p);
    at[name] = [p.x, p.y, p.z];
  }
  report.positions[String(t)] = at;
  if (process.argv.includes("--vertices")) {
    const bodies = [];
    scene.traverse((object) => {
      if (!object.isMesh) return;
      const position = object.geometry.getAttribute("position");
      const v = new THREE.Vector3();
      const points = [];
      for (let k = 0; k < position.count; k++) {
        v.fromBufferAttribute(position, k).applyMatrix4(object.matrixWorld);
        points.push([v.x, v.y, v.z]);
      }
      bodies.push({ name: object.name, vertices: points });
    });
    report.vertices = report.vertices || {};
    report.vertices[String(t)] = bodies;
  }
}
process.stdout.write(JSON.stringify(report));
