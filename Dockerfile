# The aeroeld service image, in two stages on debian:bookworm.
#
#   docker build -t aeroel .
#   docker run -d -p 8080:8080 -v aeroel-data:/var/lib/aeroel --name aeroel aeroel
#
# Stage 1 installs the build dependencies with the same script as ./run.sh, builds, and runs
# the tests; stage 2 holds only the daemon and its runtime libraries, run by a non-root user.
# scripts/container-check.sh builds this file with podman (no Docker engine on our machines)
# and smoke-tests the image.

FROM debian:bookworm AS build
ENV DEBIAN_FRONTEND=noninteractive
WORKDIR /src
# The install script first, so that its layer is reused while only the sources change.
COPY scripts/install-deps.sh scripts/install-deps.sh
RUN scripts/install-deps.sh && rm -rf /var/lib/apt/lists/*
COPY . .
# Every test but the benchmarks, whose wall-time budgets measure the build machine rather
# than the image, and the cluster tests, which start a Slurm (root daemons, ports) that has
# no place in an image build. CTEST_EXCLUDE (a ctest -E regex) leaves tests out (none needs
# ../shared, which lies outside the build context).
ARG CTEST_EXCLUDE=""
RUN scripts/build.sh \
    && cd build \
    && ctest --output-on-failure -j "$(nproc)" -LE "benchmark|cluster" --timeout 600 \
       ${CTEST_EXCLUDE:+-E "$CTEST_EXCLUDE"}

FROM debian:bookworm AS runtime
ENV DEBIAN_FRONTEND=noninteractive
# Runtime libraries only: cpp-httplib (with its OpenSSL, zlib, brotli) and SQLite.
RUN apt-get update -qq \
    && apt-get install -y -qq --no-install-recommends libcpp-httplib0.11 libsqlite3-0 \
    && rm -rf /var/lib/apt/lists/* \
    && useradd --system --home-dir /var/lib/aeroel --create-home --shell /usr/sbin/nologin aeroel
COPY --from=build /src/build/server/aeroeld /src/build/server/aeroel /usr/local/bin/
USER aeroel
WORKDIR /var/lib/aeroel
VOLUME ["/var/lib/aeroel"]
EXPOSE 8080
# bash's /dev/tcp, so the image needs no HTTP client.
HEALTHCHECK --interval=30s --timeout=5s --start-period=5s --retries=3 \
    CMD ["/bin/bash", "-c", "exec 3<>/dev/tcp/127.0.0.1/8080 && printf 'GET /healthz HTTP/1.0\\r\\n\\r\\n' >&3 && head -n 1 <&3 | grep -q ' 200 '"]
STOPSIGNAL SIGTERM
# Exec form: aeroeld is PID 1 and receives SIGTERM itself (it re-queues running cases,
# closes the database and exits 0). Flags after the image name on `docker run` are appended.
ENTRYPOINT ["/usr/local/bin/aeroeld", "--listen", "0.0.0.0:8080", "--db", "/var/lib/aeroel/aeroel.db"]
