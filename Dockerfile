# Minimal image: builds aeroel from Debian 12 packages and runs a preset. The service issue
# turns this into the aeroeld daemon image. (No Docker engine runs on the development
# machines, so this file is not exercised by CI.)
FROM debian:12-slim
WORKDIR /src
COPY . .
RUN scripts/install-deps.sh && scripts/build.sh && rm -rf /var/lib/apt/lists/*
ENTRYPOINT ["/src/build/server/aeroel"]
CMD ["run", "--preset", "free-chain", "--out", "/out/free-chain"]
