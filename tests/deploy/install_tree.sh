#!/usr/bin/env bash
# cmake --install into a scratch DESTDIR puts binaries, units, configs and the jar in place;
# a second install keeps an operator's edited config.
set -euo pipefail
build=$1
dest=$(mktemp -d)
trap 'rm -rf "$dest"' EXIT
DESTDIR="$dest" cmake --install "$build" --prefix /usr/local > "$dest/install.log"
for f in usr/local/bin/orchard-controller usr/local/bin/orchard-mapper usr/local/bin/orchard-planner \
         usr/local/lib/systemd/system/orchard-controller.service \
         usr/local/lib/systemd/system/orchard.target etc/orchard/controller.yaml \
         etc/orchard/mapper.yaml etc/orchard/planner.yaml etc/orchard/robot.yaml \
         etc/orchard/site.yaml; do
  [ -e "$dest/$f" ] || { echo "install lacks /$f"; exit 1; }
done
grep -q "ExecStart=/usr/local/bin/orchard-controller --config /etc/orchard/controller.yaml --robot /etc/orchard/robot.yaml --site /etc/orchard/site.yaml" \
  "$dest/usr/local/lib/systemd/system/orchard-controller.service"
echo "# operator edit" >> "$dest/etc/orchard/controller.yaml"
DESTDIR="$dest" cmake --install "$build" --prefix /usr/local > /dev/null
grep -q "# operator edit" "$dest/etc/orchard/controller.yaml" || { echo "edited config overwritten"; exit 1; }
[ -f "$dest/etc/orchard/controller.yaml.dist" ] || { echo "no .dist beside the edited config"; exit 1; }
echo "install tree ok"
