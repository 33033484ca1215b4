// Run the Khronos glTF-Validator (npm gltf-validator) on each file named on the command line.
// Prints one JSON object: {file: {errors, warnings, infos, hints, messages: [...]}}; external
// resources (.bin, images) are read relative to the file, so a missing one is reported.
import fs from "node:fs";
import path from "node:path";
import validator from "gltf-validator";

async function validate(file) {
  const data = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(data, {
    uri: path.basename(file),
    maxIssues: 0,
    writeTimestamp: false,
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        const target = path.resolve(path.dirname(file), decodeURIComponent(uri));
        fs.readFile(target, (err, bytes) => (err ? reject(err.toString()) : resolve(new Uint8Array(bytes))));
      }),
  });
  const issues = report.issues;
  return {
    errors: issues.numErrors,
    warnings: issues.numWarnings,
    infos: issues.numInfos,
    hints: issues.numHints,
    messages: issues.messages,
    info: report.info,
  };
}

const out = {};
for (const file of process.argv.slice(2)) {
  out[file] = await validate(file);
}
process.stdout.write(JSON.stringify(out));
