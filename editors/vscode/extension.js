// The VS Code client for .hatp files: it starts `hatp lsp` (setting `hatp.serverPath`, default
// `hatp` on PATH) over stdio and lets vscode-languageclient do the rest — diagnostics as you
// type, outline, hover, go to definition, references and completion all come from the server.
// Colouring comes from the TextMate grammar (syntaxes/hatp.tmLanguage.json), which works even
// when the server is not installed.
'use strict';

const vscode = require('vscode');
const { LanguageClient } = require('vscode-languageclient/node');

let client;

function activate(context) {
  const command = vscode.workspace.getConfiguration('hatp').get('serverPath', 'hatp');
  const serverOptions = { command, args: ['lsp'] };
  const clientOptions = {
    documentSelector: [
      { scheme: 'file', language: 'hatp' },
      { scheme: 'untitled', language: 'hatp' },
    ],
  };
  client = new LanguageClient('hatp', 'hatp language server', serverOptions, clientOptions);
  // A missing `hatp` must not break colouring: say what to configure instead.
  client.start().catch((error) => {
    vscode.window.showErrorMessage(
      `hatp: cannot start \`${command} lsp\` (${error.message}); set "hatp.serverPath".`);
  });
  context.subscriptions.push({ dispose: () => deactivate() });
}

function deactivate() {
  if (!client) return undefined;
  const stopping = client.stop();
  client = undefined;
  return stopping;
}

module.exports = { activate, deactivate };
