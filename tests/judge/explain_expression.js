// Where the expression judge looks: an occlusion map of one class's probability. The face crop
// the judge classifies (face-api's aligned box, 112 x 112) is covered by a grey square at every
// place in turn; the map shows, over the crop, how much the class's probability falls (red: the
// covered region supports the class) or rises (blue: it speaks against it) when covered.
// A tool for people tuning an expression, not a test.
// usage: NODE_PATH=.tools/face-api/node_modules node explain_expression.js IN.png OUT.png CLASS
//   CLASS: neutral happy sad angry fearful disgusted surprised
'use strict';
const fs = require('fs');
const { PNG } = require('pngjs');
const { tf, faceapi, readRgb, loadNetworks } = require('./face_api.js');

const CLASSES = ['neutral', 'happy', 'sad', 'angry', 'fearful', 'disgusted', 'surprised'];
const SIZE = 112, PATCH = 16, STRIDE = 8, SCALE = 4;

function writeImage(rgb, width, height, file) {
  const png = new PNG({ width, height });
  for (let i = 0; i < width * height; i++) {
    for (let c = 0; c < 3; c++) png.data[4 * i + c] = Math.max(0, Math.min(255, rgb[3 * i + c]));
    png.data[4 * i + 3] = 255;
  }
  fs.writeFileSync(file, PNG.sync.write(png));
}

async function main() {
  const [file, out, name] = process.argv.slice(2);
  const cls = CLASSES.indexOf(name);
  if (!file || !out || cls < 0) throw new Error('usage: explain_expression.js IN.png OUT.png ' + CLASSES.join('|'));
  await tf.setBackend('cpu');
  await tf.ready();
  await loadNetworks();
  const image = readRgb(file);
  const found = await faceapi
    .detectSingleFace(image, new faceapi.SsdMobilenetv1Options({ minConfidence: 0.2 }))
    .withFaceLandmarks();
  if (!found) throw new Error(file + ': no face found');
  const [crop] = await faceapi.extractFaceTensors(image, [found.alignedRect]);
  const face = tf.image.resizeBilinear(crop.toFloat(), [SIZE, SIZE]).dataSync();
  const net = faceapi.nets.faceExpressionNet;
  const probability = (pixels) =>
    tf.tidy(() =>
      tf.softmax(net.runNet(new faceapi.NetInput([tf.tensor3d(pixels, [SIZE, SIZE, 3])]))).dataSync()[cls]);
  const p0 = probability(face);
  const drop = new Float32Array(SIZE * SIZE), count = new Float32Array(SIZE * SIZE);
  for (let y = 0; y + PATCH <= SIZE; y += STRIDE) {
    for (let x = 0; x + PATCH <= SIZE; x += STRIDE) {
      const covered = Float32Array.from(face);
      for (let v = y; v < y + PATCH; v++)
        for (let u = x; u < x + PATCH; u++)
          for (let c = 0; c < 3; c++) covered[(v * SIZE + u) * 3 + c] = 128;
      const d = p0 - probability(covered);
      for (let v = y; v < y + PATCH; v++)
        for (let u = x; u < x + PATCH; u++) {
          drop[v * SIZE + u] += d;
          count[v * SIZE + u] += 1;
        }
    }
  }
  let largest = 1e-9;
  for (let i = 0; i < drop.length; i++) {
    drop[i] /= Math.max(1, count[i]);
    largest = Math.max(largest, Math.abs(drop[i]));
  }
  const W = SIZE * SCALE;
  const rgb = new Float32Array(W * W * 3);
  for (let v = 0; v < W; v++)
    for (let u = 0; u < W; u++) {
      const i = Math.floor(v / SCALE) * SIZE + Math.floor(u / SCALE), o = (v * W + u) * 3;
      const grey = 0.6 * (face[3 * i] + face[3 * i + 1] + face[3 * i + 2]) / 3, h = drop[i] / largest;
      rgb[o] = grey + 100 * Math.max(0, h);
      rgb[o + 1] = grey;
      rgb[o + 2] = grey + 100 * Math.max(0, -h);
    }
  writeImage(rgb, W, W, out);
  console.log(JSON.stringify({ file, class: name, p: Math.round(p0 * 1000) / 1000,
    largest_change: Math.round(largest * 1000) / 1000, map: out }));
}

main().catch((err) => {
  console.error('explain_expression: ' + (err && err.message ? err.message : err));
  process.exit(1);
});
