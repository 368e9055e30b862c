# One owcomm sweep as a Kubernetes Indexed Job: pod i runs shard i of 8 ($JOB_COMPLETION_INDEX,
# set by Kubernetes for each index) and writes /results/shard-i.jsonl onto a shared volume; once
# the Job is complete, `owcomm merge /results/shard-*.jsonl --out /results/sweep.jsonl` joins them
# (docs/sweeps.md, "Kubernetes"). The image is one with owcomm installed (cmake --install on
# Debian 12, README "Installing"); none is published. Validated by parsing (ctest -R
# DeployManifests: Indexed, completions = the shard count of the command, the shard index is
# $JOB_COMPLETION_INDEX) and by running the command with sh for every index; not run on a cluster.
apiVersion: batch/v1
kind: Job
metadata:
  name: owcomm-sweep
spec:
  completionMode: Indexed
  completions: 8        # shards: the N of --shard i/N below
  parallelism: 4        # pods at once (at most completions)
  backoffLimit: 2
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: sweep
          image: owcomm:0.1.0
          resources:
            requests: {cpu: "2", memory: 1Gi}
          command: ["/bin/sh", "-c"]
          args:
            - >-
              owcomm sweep /usr/local/share/owcomm/scenarios/standing.yaml --grid 'seed=1..64'
              --jobs 2 --shard "$JOB_COMPLETION_INDEX/8"
              --out "/results/shard-$JOB_COMPLETION_INDEX.jsonl"
          volumeMounts:
            - {name: results, mountPath: /results}
      volumes:
        - name: results
          persistentVolumeClaim: {claimName: owcomm-sweep-results}
