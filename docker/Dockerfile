# ghostflowd image: build stage compiles and tests against the same package list CI uses
# (docker/debian-packages.txt); the runtime stage holds only the binaries and their shared libs.
#   docker build -f docker/Dockerfile -t ghostflow .
#   docker run --init --stop-timeout 120 -p 127.0.0.1:8787:8787 -v ghostflow-data:/data ghostflow
# (without --init the daemon is PID 1, which it handles too: its job processes know its pid)
#   docker exec CONTAINER ghostflowd token create --data /data --user NAME   # the daemon listens on
#   0.0.0.0 inside the container, so every API request needs a token (docs/operations.md#access-control-owners-and-tokens)
FROM debian:12 AS build
WORKDIR /src
COPY docker/ docker/
RUN bash docker/install-deps.sh debian-packages.txt
COPY . .
RUN cmake -S . -B build -DCMAKE_BUILD_TYPE=Release \
 && cmake --build build -j"$(nproc)" \
 && ctest --test-dir build -LE long --output-on-failure

FROM debian:12 AS runtime
COPY docker/ /tmp/docker/
RUN bash /tmp/docker/install-deps.sh debian-runtime-packages.txt && rm -rf /var/lib/apt/lists/* /tmp/docker
COPY --from=build /src/build/server/ghostflowd /usr/local/bin/ghostflowd
COPY --from=build /src/build/client-cli/ghostflow /usr/local/bin/ghostflow
COPY --from=build /src/schema/examples /usr/share/ghostflow/examples
# The daemon runs as an unprivileged user of its own; the data directory is its, and a fresh named
# volume mounted on /data takes this ownership from the image.
RUN groupadd --system --gid 10001 ghostflow \
 && useradd --system --uid 10001 --gid 10001 --no-create-home --home-dir /nonexistent --shell /usr/sbin/nologin ghostflow \
 && mkdir -p /data && chown ghostflow:ghostflow /data
USER ghostflow
VOLUME /data
EXPOSE 8787
ENTRYPOINT ["ghostflowd", "serve", "--data", "/data", "--listen", "0.0.0.0:8787"]
