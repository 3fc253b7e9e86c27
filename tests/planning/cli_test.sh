#!/usr/bin/env bash
# CLI contract of `tactus lie` and `tactus plan`: JSON fields and exit codes
# (0 success, 2 bad input). Usage: cli_test.sh path/to/tactus
set -u
tactus=$1
fail=0
check() {  # check <name> <expected rc> <required regex or ""> -- command...
  local name=$1 want=$2 pattern=$3
  shift 4
  local out rc
  out=$("$tactus" "$@" 2>/dev/null); rc=$?
  if [[ $rc -ne $want ]]; then echo "FAIL $name: exit $rc, expected $want"; fail=1; return; fi
  if [[ -n $pattern ]] && ! grep -Eq -- "$pattern" <<<"$out"; then
    echo "FAIL $name: output lacks /$pattern/: $out"; fail=1; return
  fi
  echo "ok   $name"
}
check lie-car 0 '"rank":4' -- lie --system car --state 0,0,0,0 --length 3 --json
check lie-word 0 '"word":"\[1,\[1,2\]\]"' -- lie --system car --state 0,0,0,0 --length 3 --json
check lie-short 0 '"rank":2' -- lie --system car --state 0,0,0,0 --length 1 --json
check plan-one-pass 0 '"iterations":1' -- plan --system car --from 0,0,0,0 --to 1,1,0,0 --json
check plan-iterate 0 '"iterations":3' -- plan --system car --from 0,0,0,0 --to 1,1,0,0 --iterate --tolerance 0.01 --json
check plan-params 0 '"wheelbase_m":1' -- plan --system car --from 0,0,0,0 --to 1,1,0,0 --param wheelbase_m=1 --json
check plan-sphere 0 '"converged":true' -- plan --system sphere-plane --from 0,0,0,0,0 --to 0,0,0,0,0.0873 --iterate --tolerance 1e-6 --json
check lie-cube 0 '"face":2.*"rank":5|"rank":5.*"face":2' -- lie --system cube --state 2,0,0,0.01,0,0 --length 3 --json
check plan-cube-2-5 0 '"converged":true' -- plan --system cube --from 2,0,0,0.02,-0.01,0 --to 5,0.1,-0.1,-0.03,0.01,0.2 --iterate --tolerance 1e-4 --critical-distance 0.1 --json
check plan-cube-switch 0 '"from_face":2,' -- plan --system cube --from 2,0,0,0.02,-0.01,0 --to 5,0.1,-0.1,-0.03,0.01,0.2 --iterate --tolerance 1e-4 --critical-distance 0.1 --json
check bad-cube-face 2 '' -- plan --system cube --from 7,0,0,0,0,0 --to 5,0,0,0,0,0 --json
check bad-cube-face-fraction 2 '' -- lie --system cube --state 2.5,0,0,0,0,0 --json
check bad-cube-off-face 2 '' -- plan --system cube --from 2,0,0,0.5,0,0 --to 5,0,0,0,0,0 --json
check bad-cube-no-face 2 '' -- lie --system cube --state 0,0,0,0,0 --json
check bad-system 2 '' -- lie --system boat --state 0 --json
check bad-state-size 2 '' -- plan --system car --from 0,0,0 --to 1,1,0,0 --json
check bad-param 2 '' -- plan --system car --from 0,0,0,0 --to 1,1,0,0 --param wheelbase_m=-1 --json
check bad-param-name 2 '' -- plan --system car --from 0,0,0,0 --to 1,1,0,0 --param mass=1 --json
check bad-length 2 '' -- lie --system car --state 0,0,0,0 --length 7 --json
check bad-chart 2 '' -- plan --system car --from 0,0,0,0 --to 1,1,0,2 --json
check bad-tolerance 2 '' -- plan --system car --from 0,0,0,0 --to 1,1,0,0 --iterate --tolerance -1 --json
check bad-nominal 2 '' -- plan --system car --from 0,0,0,0 --to 1,1,0,0 --nominal sideways --json
check manip-rotate 0 '"released":true' -- manip rotate --axis -1,1,1 --angle-deg 30 --sample-period-s 0.02 --json
check manip-rotate-3 0 '"samples":501' -- manip rotate --axis 0,0,1 --angle-deg 30 --fingers 1,3,4 --model CF --sample-period-s 0.02 --json
check manip-twist 0 '"kind":"reconfiguration"' -- manip reconfigure --finger 1 --delta-deg 0,0,0,0,-5 --sample-period-s 0.05 --json
check manip-limit 0 '"status":"near_singular"' -- manip rotate --axis 1,0,0 --angle-deg 60 --model CF --sample-period-s 0.05 --json
check manip-bad-axis 2 '' -- manip rotate --axis 0,0,0 --angle-deg 30 --json
check manip-bad-model 2 '' -- manip rotate --angle-deg 30 --model glue --json
check manip-bad-finger 2 '' -- manip reconfigure --finger 2 --fingers 1,3 --delta-deg 0,0,0,0,1 --json
check manip-twist-seed 0 '"sub_moves":1' -- manip reconfigure --finger 1 --delta-deg 0,0,0,0,-5 --seed --sample-period-s 0.05 --json
check manip-sub-moves 0 '"sub_moves":3' -- manip reconfigure --finger 1 --delta-deg 0,0,0,0,-5 --sub-moves 3 --sample-period-s 0.05 --json
check manip-reconf-dt8 0 '"sample_period_s":0.256' -- manip reconfigure --finger 1 --delta-deg 0,0,0,0,-5 --json
check manip-reconf-passes 0 '"intermediate_passes":2' -- manip reconfigure --finger 1 --delta-deg 0,0,0,0,-5 --sub-moves 2 --intermediate-passes 2 --json
check manip-bad-return 2 '' -- manip reconfigure --finger 1 --delta-deg 0,0,0,0,-5 --finger-return 2 --json
check manip-bad-delta 2 '' -- manip reconfigure --finger 1 --delta-deg 0,0,0 --json
exit $fail
