// An expression judge nobody here wrote: the face detector and the FER model (7 classes) that
// the npm package @vladmandic/face-api ships, run on the CPU through TensorFlow.js's WASM
// backend (no native add-on, no download at run time: the weights are in the package).
// usage: NODE_PATH=.tools/face-api/node_modules node judge_expressions.js a.png [b.png ...]
// Prints one JSON line per image: {file, face, score, best, p, expressions{...}}.
'use strict';
const fs = require('fs');
const path = require('path');
const { PNG } = require('pngjs');
const tf = require('@tensorflow/tfjs');
const wasm = require('@tensorflow/tfjs-backend-wasm');
const faceapi = require('@vladmandic/face-api/dist/face-api.node-wasm.js');

function rgbTensor(file) {
  const png = PNG.sync.read(fs.readFileSync(file));
  const rgb = new Uint8Array(png.width * png.height * 3);
  for (let i = 0, j = 0; i < png.data.length; i += 4) {
    rgb[j++] = png.data[i];
    rgb[j++] = png.data[i + 1];
    rgb[j++] = png.data[i + 2];
  }
  return tf.tensor3d(rgb, [png.height, png.width, 3], 'int32');
}

async function main() {
  const files = process.argv.slice(2);
  if (files.length === 0) throw new Error('usage: judge_expressions.js IMAGE.png ...');
  wasm.setWasmPaths(path.dirname(require.resolve('@tensorflow/tfjs-backend-wasm')) + '/');
  await tf.setBackend('wasm');
  await tf.ready();
  const models = path.join(path.dirname(require.resolve('@vladmandic/face-api/package.json')), 'model');
  await faceapi.nets.ssdMobilenetv1.loadFromDisk(models);
  await faceapi.nets.faceLandmark68Net.loadFromDisk(models);
  await faceapi.nets.faceExpressionNet.loadFromDisk(models);
  for (const file of files) {
    const t = rgbTensor(file);
    const found = await faceapi
      .detectSingleFace(t, new faceapi.SsdMobilenetv1Options({ minConfidence: 0.2 }))
      .withFaceLandmarks()
      .withFaceExpressions();
    t.dispose();
    if (!found) {
      console.log(JSON.stringify({ file, face: false }));
      continue;
    }
    const e = found.expressions;
    const expressions = {};
    for (const k of Object.keys(e)) expressions[k] = Math.round(e[k] * 1000) / 1000;
    const best = Object.keys(expressions).reduce((a, b) => (expressions[a] >= expressions[b] ? a : b));
    console.log(JSON.stringify({
      file, face: true, score: Math.round(found.detection.score * 1000) / 1000, best,
      p: expressions[best], expressions,
    }));
  }
}

main().catch((err) => {
  console.error('judge_expressions: ' + (err && err.message ? err.message : err));
  process.exit(1);
});
