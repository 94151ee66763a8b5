"""The LLM client of PSL's Plan module (tasks/psl/plan.py): any OpenAI-compatible
chat-completions endpoint at temperature 0, every answer cached on disk so that reruns are offline
and identical."""
from __future__ import annotations

import hashlib
import json
import os
import tempfile
import urllib.error
import urllib.request
from pathlib import Path

from tasks.psl import PlanError, one_line


class ChatClient:
    """POST {url}/chat/completions (OpenAI-compatible) at temperature 0, one answer per prompt
    cached as cache_dir/<sha256(model + "\\n" + prompt)>.json; a cached answer needs no network
    and no API key."""

    def __init__(self, url: str, model: str, api_key_env: str = "OPENAI_API_KEY",
                 timeout_s: float = 60, cache_dir: str | os.PathLike = "results/plans"):
        self.url, self.model, self.api_key_env = str(url).rstrip("/"), str(model), str(api_key_env)
        self.timeout_s, self.cache_dir = float(timeout_s), Path(cache_dir)

    @classmethod
    def from_cfg(cls, llm_cfg) -> ChatClient:
        return cls(llm_cfg["url"], llm_cfg["model"], llm_cfg.get("api_key_env", "OPENAI_API_KEY"),
                   llm_cfg.get("timeout_s", 60), llm_cfg.get("cache_dir", "results/plans"))

    def cache_path(self, prompt_text: str) -> Path:
        key = hashlib.sha256(f"{self.model}\n{prompt_text}".encode()).hexdigest()
        return self.cache_dir / f"{key}.json"

    def complete(self, prompt_text: str) -> str:
        path = self.cache_path(prompt_text)
        if path.exists():
            try:
                return json.loads(path.read_text())["response"]
            except (OSError, ValueError, KeyError, TypeError) as e:
                raise PlanError(f"plan cache {path} is unreadable ({one_line(e)}); delete it to "
                                f"ask plan.llm again") from None
        response = self._post(prompt_text)
        self._write(path, {"model": self.model, "prompt": prompt_text, "response": response,
                           "url": self.url})
        return response

    def _post(self, prompt_text: str) -> str:
        key = os.environ.get(self.api_key_env)
        if not key:
            raise PlanError(f"plan.source=llm needs an API key in the environment variable "
                            f"{self.api_key_env} (plan.llm.api_key_env), which is not set; "
                            f"or use plan.source=cached")
        body = json.dumps({"model": self.model, "temperature": 0,
                           "messages": [{"role": "user", "content": prompt_text}]}).encode()
        request = urllib.request.Request(
            f"{self.url}/chat/completions", data=body, method="POST",
            headers={"Content-Type": "application/json", "Authorization": f"Bearer {key}"})
        try:
            with urllib.request.urlopen(request, timeout=self.timeout_s) as reply:
                return json.loads(reply.read().decode())["choices"][0]["message"]["content"]
        except urllib.error.HTTPError as e:
            reason = f"HTTP {e.code} {e.reason}"
        except urllib.error.URLError as e:
            reason = str(e.reason)
        except (OSError, ValueError, KeyError, IndexError, TypeError) as e:  # timeout, bad JSON
            reason = f"{type(e).__name__}: {e}"
        raise PlanError(f"plan.llm.url {self.url} unreachable: {one_line(reason)}; "
                        f"use plan.source=cached or check the endpoint")

    @staticmethod
    def _write(path: Path, record: dict) -> None:
        # tmp file + os.replace: a crash mid-write never leaves a half answer to be read back.
        path.parent.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile("w", dir=path.parent, suffix=".tmp", delete=False) as f:
            json.dump(record, f, indent=1)
        os.replace(f.name, path)
