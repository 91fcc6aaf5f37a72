# Sourced by CLI scripts that check a report.html as a person sees it:
#   report_probe HTML TABLES MIN_HEIGHT SCRATCH
# lays HTML out in headless Chromium and prints "LAID TABLES": the <svg> elements laid out
# wider than 100 px and higher than MIN_HEIGHT px, and the elements matching the CSS selector
# list TABLES. Returns 1 when Chromium gave no answer; 2 when there is no chromium.
report_probe() {
  local html="$1" tables="$2" min_height="$3" scratch="$4"
  command -v chromium > /dev/null || return 2
  local probe='<script>addEventListener("load",function(){var n=0;document.querySelectorAll("svg").forEach(function(s){var b=s.getBBox();if(b.width>100)if(b.height>'"$min_height"')n++;});var p=document.createElement("pre");p.id="probe";p.textContent="laid="+n+" tables="+document.querySelectorAll("'"$tables"'").length;document.body.appendChild(p);});</script>'
  sed "s|</body>|$probe</body>|" "$html" > "$scratch/probe.html"
  timeout 120 chromium --headless --disable-gpu --no-sandbox --no-first-run \
    --disable-extensions --disable-background-networking --virtual-time-budget=5000 \
    --user-data-dir="$scratch/chromium-profile" --dump-dom "file://$scratch/probe.html" \
    > "$scratch/dom.html" 2> "$scratch/chromium.log"
  grep -o 'laid=[0-9]* tables=[0-9]*' "$scratch/dom.html" |
    sed 's/laid=\([0-9]*\) tables=\([0-9]*\)/\1 \2/' | grep . || return 1
}
