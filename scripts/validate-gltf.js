#!/usr/bin/env node
// Validates glTF 2.0 files with the Khronos glTF-Validator (npm package gltf-validator, installed
// by scripts/install-deps.sh into $MANIKIN_GLTF_VALIDATOR_DIR, default /opt/gltf-validator).
// usage: node scripts/validate-gltf.js FILE.glb|FILE.gltf ...
// Prints each file's error / warning / info counts and its first 20 errors and warnings; exits 1 when any
// file has an error (or cannot be read), 2 when the validator is not installed.
'use strict';
const fs = require('fs');
const path = require('path');

const dir = process.env.MANIKIN_GLTF_VALIDATOR_DIR || '/opt/gltf-validator';
let validator;
try {
  validator = require(path.join(dir, 'node_modules', 'gltf-validator'));
} catch (e) {
  console.error(`gltf-validator is not installed in ${dir} (run scripts/install-deps.sh): ${e.message}`);
  process.exit(2);
}

async function validate(file) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 100,
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        fs.readFile(path.join(path.dirname(file), decodeURIComponent(uri)), (err, data) =>
          err ? reject(err.toString()) : resolve(new Uint8Array(data)));
      }),
  });
  const i = report.issues;
  console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos`);
  let shown = 0;
  for (const m of i.messages)
    if (m.severity <= 1 && shown++ < 20) console.log(`  ${m.severity === 0 ? 'error' : 'warning'} ${m.code} ${m.pointer || ''}: ${m.message}`);
  return i.numErrors;
}

(async () => {
  const files = process.argv.slice(2);
  if (files.length === 0) {
    console.error('usage: validate-gltf.js FILE.glb|FILE.gltf ...');
    process.exit(2);
  }
  let errors = 0;
  for (const f of files) {
    try {
      errors += await validate(f);
    } catch (e) {
      console.log(`${f}: cannot validate: ${e}`);
      errors += 1;
    }
  }
  process.exit(errors > 0 ? 1 : 0);
})();
