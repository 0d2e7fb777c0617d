// `npm run fuzz`: 10^5 seeded inputs per parser.
import { fuzzAll } from './fuzz';
const count = Number(process.argv.find((a) => a.startsWith('--count='))?.slice(8) ?? 100_000);
const t0 = Date.now();
for (const r of fuzzAll(count)) console.log(`${r.parser}: ${r.inputs} inputs, ${r.loaded} loaded, ${r.rejected} rejected, slowest ${r.slowestMs.toFixed(1)} ms`);
console.log(`done in ${((Date.now() - t0) / 1000).toFixed(0)} s`);
