// An expression judge nobody here wrote: the face detector and the FER model (7 classes) that
// the npm package @vladmandic/face-api ships, run on the CPU through TensorFlow.js's WASM
// backend (no native add-on, no download at run time: the weights are in the package).
// usage: NODE_PATH=.tools/face-api/node_modules node judge_expressions.js a.png [b.png ...]
// Prints one JSON line per image: {file, face, score, best, p, expressions{...}}.
'use strict';
const path = require('path');
const wasm = require('@tensorflow/tfjs-backend-wasm');
const { tf, faceapi, readRgb, loadNetworks } = require('./face_api.js');

async function main() {
  const files = process.argv.slice(2);
  if (files.length === 0) throw new Error('usage: judge_expressions.js IMAGE.png ...');
  wasm.setWasmPaths(path.dirname(require.resolve('@tensorflow/tfjs-backend-wasm')) + '/');
  await tf.setBackend('wasm');
  await tf.ready();
  await loadNetworks();
  for (const file of files) {
    const t = readRgb(file);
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
