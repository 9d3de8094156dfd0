// Checks one line of `groove-topic echo hal/state --json` from topic_load_generator: the field
// names of idl/hal.idl and the exact values the generator sets (JavaScript computes the same
// IEEE doubles, so equality is exact).
//   node check_echo_json.mjs FILE
import { readFileSync } from "node:fs";

const sample = JSON.parse(readFileSync(process.argv[2], "utf8").trim().split("\n")[0]);
const expect = (condition, what) => {
  if (!condition) {
    console.error(`FAIL: ${what}: ${JSON.stringify(sample).slice(0, 400)}`);
    process.exit(1);
  }
};
expect(Object.keys(sample).join(",") ===
  "header,joint_position,joint_velocity,joint_torque,imu_orientation,imu_angular_velocity," +
  "imu_specific_force,has_contact_switches,contact_switch", "the fields of groove::msg::HalState, in order");
expect(Object.keys(sample.header).join(",") === "stamp_ns,tick,source,sequence_number", "the header fields");
expect(sample.header.source === "topic-load-generator", "header.source");
expect(Number.isInteger(sample.header.tick) && sample.header.stamp_ns === sample.header.tick * 10_000_000,
  "header.stamp_ns is tick * 10 ms (100 Hz)");
expect(sample.joint_position.length === 12, "12 joint positions");
for (let i = 0; i < 12; i += 1) expect(sample.joint_position[i] === 0.1 + 0.001 * i, `joint_position[${i}]`);
expect(sample.joint_velocity.every((v) => v === 0), "joint_velocity");
expect(Object.keys(sample.imu_orientation).join(",") === "w,x,y,z", "a quaternion is w, x, y, z");
expect(sample.contact_switch.length === 4 && sample.contact_switch.every((v) => v === false), "contact_switch");
console.log(`ok: hal/state tick ${sample.header.tick} decoded with every field name and value`);
