#!/usr/bin/env node
// Validates glTF files with the Khronos glTF Validator (npm gltf-validator,
// installed by scripts/setup into build/tools/gltf-validator), printing each
// file's error and warning counts and its errors; exits 1 if any file has an
// error, 2 when the validator is not installed or a file cannot be read.
// Usage: node scripts/validate-gltf.js FILE.glb...
'use strict';
const fs = require('fs');
const path = require('path');

const installed = path.join(__dirname, '..', 'build', 'tools', 'gltf-validator', 'node_modules', 'gltf-validator');
let validator;
try {
  validator = require(process.env.DIMPLE_GLTF_VALIDATOR || installed);
} catch (e) {
  console.error(`validate-gltf: the glTF Validator is not installed (run scripts/setup): ${e.message}`);
  process.exit(2);
}

async function main(files) {
  let failed = false;
  for (const file of files) {
    let bytes;
    try {
      bytes = new Uint8Array(fs.readFileSync(file));
    } catch (e) {
      console.error(`validate-gltf: ${file}: ${e.message}`);
      process.exit(2);
    }
    const report = await validator.validateBytes(bytes, { uri: file, maxIssues: 100 });
    const issues = report.issues;
    console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings`);
    for (const m of issues.messages.filter((m) => m.severity === 0))
      console.log(`  ${m.code}: ${m.message} (${m.pointer || ''})`);
    if (issues.numErrors > 0) failed = true;
  }
  process.exit(failed ? 1 : 0);
}

main(process.argv.slice(2));
