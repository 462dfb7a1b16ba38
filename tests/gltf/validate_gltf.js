#!/usr/bin/env node
// Validates glTF files with the Khronos glTF validator (npm package gltf-validator, installed by
// scripts/setup.sh into .tools/gltf-validator; found through NODE_PATH). Prints the summary and
// every issue; exits 1 when a file has errors, or warnings (infos and hints are reported only).
//   usage: validate_gltf.js FILE.glb [FILE.gltf ...]
'use strict';
const fs = require('fs');
const path = require('path');
const validator = require('gltf-validator');

async function validate(file) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0,
    externalResourceFunction: (uri) =>
      Promise.reject(new Error('external resource ' + uri + ': the export embeds everything')),
  });
  const s = report.issues;
  console.log(`${file}: ${s.numErrors} errors, ${s.numWarnings} warnings, ${s.numInfos} infos, ` +
              `${s.numHints} hints (validator ${report.validatorVersion})`);
  for (const m of s.messages)
    console.log(`  [${['error', 'warning', 'info', 'hint'][m.severity]}] ${m.code} ${m.pointer || ''}: ${m.message}`);
  const info = report.info || {};
  console.log(`  ${info.drawCallCount} draw calls, ${info.animationCount} animations, ` +
              `${info.totalVertexCount} vertices, ${info.totalTriangleCount} triangles, ` +
              `max attributes ${info.maxAttributes}`);
  return s.numErrors === 0 && s.numWarnings === 0;
}

(async () => {
  const files = process.argv.slice(2);
  if (files.length === 0) {
    console.error('usage: validate_gltf.js FILE...');
    process.exit(2);
  }
  let ok = true;
  for (const f of files) {
    try {
      ok = (await validate(f)) && ok;
    } catch (e) {
      console.error(`${f}: ${e.message || e}`);
      ok = false;
    }
  }
  process.exit(ok ? 0 : 1);
})();
