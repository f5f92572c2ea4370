// The mdesc extension: starts `mdesc lsp` for PDDL files and worlds, and stops it with VS Code.
// Everything else (diagnostics, fixes, hover, completion, rename, formatting) is the server's.

import * as vscode from "vscode";
import {
  LanguageClient,
  LanguageClientOptions,
  ServerOptions,
  TransportKind,
} from "vscode-languageclient/node";

let client: LanguageClient | undefined;

export async function activate(context: vscode.ExtensionContext): Promise<void> {
  const config = vscode.workspace.getConfiguration("mdesc");
  const command = config.get<string>("path", "mdesc");
  const debounce = config.get<number>("debounceMs", 5);
  const run = {
    command,
    args: ["lsp", "--debounce-ms", String(debounce)],
    transport: TransportKind.stdio,
  };
  const serverOptions: ServerOptions = { run, debug: run };
  const clientOptions: LanguageClientOptions = {
    documentSelector: [
      { scheme: "file", language: "pddl" },
      { scheme: "file", language: "mdesc-world" },
      { scheme: "file", pattern: "**/*.world.json" },
    ],
  };
  client = new LanguageClient("mdesc", "mdesc", serverOptions, clientOptions);
  context.subscriptions.push(
    vscode.commands.registerCommand("mdesc.restart", async () => {
      await client?.restart();
    }),
  );
  await client.start();
}

export async function deactivate(): Promise<void> {
  if (client) await client.stop();
  client = undefined;
}
